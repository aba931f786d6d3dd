#include "experiment/stage.hpp"

#include <algorithm>
#include <optional>

namespace micro3d {
namespace {

namespace fs = std::filesystem;

std::optional<fs::file_time_type> time_of(const fs::path& p) {
  std::error_code ec;
  const fs::file_time_type t = fs::last_write_time(p, ec);
  if (ec) return std::nullopt;
  return t;
}

}  // namespace

bool is_done(const Stage& stage) {
  std::optional<fs::file_time_type> newest_input, oldest_output;
  for (const fs::path& p : stage.inputs) {
    const auto t = time_of(p);
    if (!t) return false;
    newest_input = newest_input ? std::max(*newest_input, *t) : *t;
  }
  for (const fs::path& p : stage.outputs) {
    const auto t = time_of(p);
    if (!t) return false;
    oldest_output = oldest_output ? std::min(*oldest_output, *t) : *t;
  }
  return !newest_input || !oldest_output || *oldest_output >= *newest_input;
}

StageWork& StageWork::operator+=(const StageWork& other) {
  for (int k = 0; k < kWorkCount; ++k) counts[k] += other.counts[k];
  evaluation_seconds += other.evaluation_seconds;
  return *this;
}

bool run_stage(const Stage& stage) {
  if (is_done(stage)) return false;
  StageWork ignored;
  stage.work(ignored);
  return true;
}

}  // namespace micro3d
