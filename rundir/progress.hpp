#pragma once
// Progress of a long run on stderr: a bar redrawn in place on a terminal,
// one plain line per generation otherwise (logs, batch jobs).
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "rundir/run_files.hpp"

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

// The same for co-evolution: both sides' best objectives and the games
// simulated per second.
class CoevolutionProgress {
 public:
  CoevolutionProgress(int total_generations, std::vector<std::string> objective_names,
                      std::vector<std::string> side_names, int done_generations = 0,
                      std::FILE* out = stderr);
  // `games`: skirmishes simulated by this process so far.
  void update(int generation, const std::vector<GenerationRecord>& sides, std::uint64_t games,
              double seconds);
  void finish();

 private:
  int total_;
  std::vector<std::string> names_, sides_;
  std::FILE* out_;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int done_generations_;
};

// The same for chromosomes scored outside evolution (`micro3d evaluate`, the
// experiment's statistics stage), which have no generations or
// hypervolumes: "LABEL: DONE/TOTAL chromosomes, RATE/s, left CLOCK". On a
// terminal the line is redrawn after each batch; otherwise (a log) a line is
// printed as each tenth is passed. Nothing is printed in the first
// `quiet_seconds`, so that short evaluations print nothing. `done_before`:
// chromosomes scored before this process started (a resumed evaluation),
// so that the rate and the time left count only this process's work.
class EvaluationProgress {
 public:
  EvaluationProgress(std::string label, std::size_t total, std::size_t done_before = 0,
                     std::FILE* out = stderr, double quiet_seconds = 1);
  void update(std::size_t done);
  void finish();

 private:
  std::string label_;
  std::size_t total_, done_before_;
  std::FILE* out_;
  double quiet_seconds_;
  bool terminal_;
  bool drawn_ = false;
  std::size_t tenths_printed_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace micro3d
