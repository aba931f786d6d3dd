#pragma once
// Progress of a long run on stderr: a bar redrawn in place on a terminal,
// one plain line per generation otherwise (logs, batch jobs).
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "evolve/run_files.hpp"

namespace micro3d {

class GenerationProgress {
 public:
  // `done_generations` and `done_evaluations`: what was already done before
  // this process started (a resumed run), so rates and time left count only
  // this process's work.
  GenerationProgress(int total_generations, std::vector<std::string> objective_names,
                     int done_generations = 0, std::uint64_t done_evaluations = 0,
                     std::FILE* out = stderr);
  void update(const GenerationRecord& record, std::uint64_t cache_hits);
  // Ends the bar's line on a terminal.
  void finish();

 private:
  int total_;
  std::vector<std::string> names_;
  std::FILE* out_;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int done_generations_;
  std::uint64_t done_evaluations_;
};

}  // namespace micro3d
