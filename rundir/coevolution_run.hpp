#pragma once
// Drives a co-evolution (nsga2/coevolution.hpp) through a run directory,
// as run_evolution does one population (docs/COEVOLUTION.md, "The run
// directory"): generation 0 or the last checkpoint, then generation after
// generation, writing each side's population, front and generation table,
// the generation's games, the opponents, champions and hall of fame, and
// last the checkpoint. Killed at any moment, it resumes from the last
// checkpoint and ends bit-identical to an uninterrupted run; SIGINT stops
// it after the current generation's files.
#include <array>
#include <cstdint>
#include <string>

#include "nsga2/coevolution.hpp"
#include "rundir/evolution_run.hpp"

namespace micro3d {

struct CoevolutionRunSettings {
  std::string dir;
  int generations = 0;   // total, generation 0 included
  bool resume = false;   // continue from DIR/checkpoint.json
  std::string run_yaml;  // written to DIR/run.yaml when the run starts
  CoevolutionSettings coevolution;
  std::uint64_t seed = 1;
  std::array<std::string, kGameSides> side_names = {"player", "opponent"};  // folders
  bool progress = true;                                                     // report on stderr
};

RunResult run_coevolution(TwoPlayerGame& game, const CoevolutionRunSettings& settings);

// The champions and the last generation of a finished or interrupted run,
// from DIR/checkpoint.json.
struct StoredCoevolution {
  int generation = -1;
  std::array<std::vector<Champion>, kGameSides> champions;
};
StoredCoevolution read_stored_coevolution(const std::string& dir, const TwoPlayerGame& game);

}  // namespace micro3d
