#include "experiment/score_checkpoint.hpp"

#include <charconv>
#include <sstream>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/csv_table.hpp"
#include "base/digest.hpp"
#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "base/yaml_reader.hpp"

namespace micro3d {
namespace {

constexpr const char* kMagic = "micro3d scores";
const std::vector<std::string> kColumns{"index", "damage_done", "survival"};

// "KEY,VALUE" with VALUE the whole rest of the line.
bool take_field(const std::string& line, const std::string& key, std::string& value) {
  if (line.rfind(key + ",", 0) != 0) return false;
  value = line.substr(key.size() + 1);
  return true;
}

// The whole of `text` as a number; for a double, what exact_decimal wrote
// ("inf" and "nan" included) reads back to the same bits.
template <typename T, typename... Base>
bool parse_whole(const std::string& text, T& v, Base... base) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v, base...);
  return r.ec == std::errc() && r.ptr == end && !text.empty();
}

}  // namespace

ScoreCheckpoint::ScoreCheckpoint(std::filesystem::path file, std::uint64_t fingerprint,
                                 std::size_t genomes, double interval_seconds)
    : file_(std::move(file)),
      fingerprint_(fingerprint),
      genomes_(genomes),
      interval_(interval_seconds) {}

std::size_t ScoreCheckpoint::restore(std::span<double> out,
                                     const std::function<void(const std::string&)>& note) {
  std::error_code ec;
  if (!std::filesystem::exists(file_, ec)) return 0;
  const std::string path = file_.string();
  std::istringstream in(read_text_file(path));
  std::string line, value;
  int number = 0;
  auto bad = [&](const std::string& what) {
    return InputError(path + ":" + std::to_string(number) + ": " + what);
  };
  auto next = [&] {
    ++number;
    return static_cast<bool>(std::getline(in, line));
  };
  if (!next() || line != kMagic) throw bad("not a micro3d scores file (no 'micro3d scores' line)");
  std::uint64_t fingerprint = 0;
  if (!next() || !take_field(line, "fingerprint", value) || !parse_whole(value, fingerprint, 16))
    throw bad("expected 'fingerprint,<16 hex digits>'");
  std::size_t genomes = 0;
  if (!next() || !take_field(line, "genomes", value) || !parse_whole(value, genomes))
    throw bad("expected 'genomes,<count>'");
  if (!next() || line != csv_header(kColumns)) throw bad("expected '" + csv_header(kColumns) + "'");
  if (fingerprint != fingerprint_ || genomes != genomes_) {
    note(path + ": made for other chromosomes or scenarios; scoring from the start");
    return 0;
  }
  std::size_t done = 0;
  while (next()) {
    const std::vector<std::string> cells = split_csv_line(line);
    std::size_t index = 0;
    double damage = 0, survival = 0;
    if (cells.size() != kColumns.size() || !parse_whole(cells[0], index) ||
        !parse_whole(cells[1], damage) || !parse_whole(cells[2], survival))
      throw bad("expected '" + csv_header(kColumns) + "'");
    if (index != done || done >= genomes_ || 2 * done + 2 > out.size())
      throw bad("expected the row of genome " + std::to_string(done));
    out[2 * done] = damage, out[2 * done + 1] = survival;
    ++done;
  }
  return done;
}

void ScoreCheckpoint::save(std::size_t done, std::span<const double> out) {
  const auto now = std::chrono::steady_clock::now();
  if (done < genomes_ && std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  std::string text = std::string(kMagic) + "\nfingerprint," + digest_hex(fingerprint_) +
                     "\ngenomes," + std::to_string(genomes_) + "\n" + csv_header(kColumns) + "\n";
  for (std::size_t g = 0; g < done; ++g)
    text += std::to_string(g) + "," + exact_decimal(out[2 * g]) + "," +
            exact_decimal(out[2 * g + 1]) + "\n";
  write_file_atomically(file_.string(), text);
}

}  // namespace micro3d
