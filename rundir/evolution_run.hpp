#pragma once
// Drives NSGA-II through a run directory: generation 0 or the last
// checkpoint, then generation after generation, writing the population, the
// front, the generation table and a checkpoint after each. A run killed at
// any moment resumes from its last checkpoint and ends bit-identical to an
// uninterrupted one; SIGINT stops it after the current generation's files.
#include <cstdint>
#include <string>

#include "nsga2/nsga2.hpp"

namespace micro3d {

struct RunSettings {
  std::string dir;
  int generations = 0;   // total, generation 0 included
  bool resume = false;   // continue from DIR/checkpoint.json
  std::string run_yaml;  // written to DIR/run.yaml when the run starts
  Nsga2Settings ga;
  std::uint64_t seed = 1;
  bool progress = true;  // report on stderr
};

enum class RunResult { kFinished, kInterrupted };

RunResult run_evolution(Problem& problem, const RunSettings& settings);

// The NSGA-II generator's seed for a run seed (problems take other streams).
std::uint64_t algorithm_seed(std::uint64_t run_seed);

}  // namespace micro3d
