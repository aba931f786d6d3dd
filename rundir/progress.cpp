#include "rundir/progress.hpp"

#include <unistd.h>

#include <algorithm>

namespace micro3d {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace

GenerationProgress::GenerationProgress(int total, std::vector<std::string> names,
                                       int done_generations, std::uint64_t done_evaluations,
                                       std::FILE* out)
    : total_(total),
      names_(std::move(names)),
      out_(out),
      terminal_(::isatty(::fileno(out)) != 0),
      done_generations_(done_generations),
      done_evaluations_(done_evaluations) {}

void GenerationProgress::update(const GenerationRecord& r, std::uint64_t cache_hits) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int done_here = r.generation + 1 - done_generations_;
  const double rate = elapsed > 0 ? (r.evaluations - done_evaluations_) / elapsed : 0;
  const int left = total_ - 1 - r.generation;
  const double eta = done_here > 0 ? elapsed / done_here * left : 0;
  std::string best;
  for (std::size_t k = 0; k < names_.size() && k < r.best.size(); ++k) {
    char b[64];
    std::snprintf(b, sizeof b, " %s %.3f", names_[k].c_str(), r.best[k]);
    best += b;
  }
  char line[512];
  if (terminal_) {
    const int width = 24;
    const int filled = total_ > 1 ? width * (r.generation + 1) / total_ : width;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::snprintf(line, sizeof line, "\r[%s] gen %d/%d  %.1f eval/s  hv %.4f  best%s  left %s  ",
                  bar.c_str(), r.generation, total_ - 1, rate, r.hypervolume, best.c_str(),
                  clock_text(eta).c_str());
    drawn_ = true;
  } else {
    std::snprintf(
        line, sizeof line,
        "generation %d/%d evaluations %llu (cached %llu) hypervolume %.6f best%s front %d "
        "elapsed %s left %s\n",
        r.generation, total_ - 1, static_cast<unsigned long long>(r.evaluations),
        static_cast<unsigned long long>(cache_hits), r.hypervolume, best.c_str(), r.front_size,
        clock_text(r.seconds).c_str(), clock_text(eta).c_str());
  }
  std::fputs(line, out_);
  std::fflush(out_);
}

void GenerationProgress::finish() {
  if (terminal_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

CoevolutionProgress::CoevolutionProgress(int total, std::vector<std::string> names,
                                         std::vector<std::string> sides, int done_generations,
                                         std::FILE* out)
    : total_(total),
      names_(std::move(names)),
      sides_(std::move(sides)),
      out_(out),
      terminal_(::isatty(::fileno(out)) != 0),
      done_generations_(done_generations) {}

void CoevolutionProgress::update(int generation, const std::vector<GenerationRecord>& records,
                                 std::uint64_t games, double seconds) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int done_here = generation + 1 - done_generations_;
  const double rate = elapsed > 0 ? games / elapsed : 0;
  const double eta = done_here > 0 ? elapsed / done_here * (total_ - 1 - generation) : 0;
  std::string best;
  for (std::size_t s = 0; s < records.size() && s < sides_.size(); ++s) {
    best += "  " + sides_[s];
    for (std::size_t k = 0; k < names_.size() && k < records[s].best.size(); ++k) {
      char b[64];
      std::snprintf(b, sizeof b, " %.3f", records[s].best[k]);
      best += b;
    }
  }
  char line[512];
  if (terminal_) {
    const int width = 24;
    const int filled = total_ > 1 ? width * (generation + 1) / total_ : width;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::snprintf(line, sizeof line, "\r[%s] gen %d/%d  %.0f games/s  best%s  left %s  ",
                  bar.c_str(), generation, total_ - 1, rate, best.c_str(), clock_text(eta).c_str());
    drawn_ = true;
  } else {
    std::snprintf(line, sizeof line,
                  "generation %d/%d games simulated %llu best%s elapsed %s left %s\n", generation,
                  total_ - 1, static_cast<unsigned long long>(games), best.c_str(),
                  clock_text(seconds).c_str(), clock_text(eta).c_str());
  }
  std::fputs(line, out_);
  std::fflush(out_);
}

void CoevolutionProgress::finish() {
  if (terminal_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

EvaluationProgress::EvaluationProgress(std::string label, std::size_t total,
                                       std::size_t done_before, std::FILE* out,
                                       double quiet_seconds)
    : label_(std::move(label)),
      total_(total),
      done_before_(done_before),
      out_(out),
      quiet_seconds_(quiet_seconds),
      terminal_(::isatty(::fileno(out)) != 0),
      tenths_printed_(total > 0 ? 10 * done_before / total : 0) {}

void EvaluationProgress::update(std::size_t done) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < quiet_seconds_ || done <= done_before_ || total_ == 0) return;
  const std::size_t tenths = 10 * done / total_;
  if (!terminal_ && tenths <= tenths_printed_) return;
  tenths_printed_ = tenths;
  const double here = static_cast<double>(done - done_before_);
  const double left = elapsed / here * static_cast<double>(total_ - done);
  std::fprintf(out_, "%s%s: %zu/%zu chromosomes, %.1f/s, left %s%s", terminal_ ? "\r" : "",
               label_.c_str(), done, total_, here / elapsed, clock_text(left).c_str(),
               terminal_ ? "   " : "\n");
  std::fflush(out_);
  drawn_ = true;
}

void EvaluationProgress::finish() {
  if (terminal_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
}

}  // namespace micro3d
