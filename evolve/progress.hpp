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
  GenerationProgress(int total_generations, std::vector<std::string> objective_names,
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
  int first_generation_ = -1;
  std::uint64_t first_evaluations_ = 0;
};

}  // namespace micro3d
