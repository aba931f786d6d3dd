#pragma once
// An evolution experiment (configs/experiments/*.yaml): which side evolves,
// on which scenarios, against which fixed controller, with which GA settings.
#include <cstdint>
#include <string>
#include <vector>

namespace micro3d {

// How the runs place the units of their scenarios (docs/EVOLUTION.md): once
// from the run's seed, afresh every generation, or once from the
// experiment's placement_seed, the same maps for every run.
enum class Placements { kOnce, kEveryGeneration, kShared };
const char* placements_name(Placements p);  // as in the YAML: once, every-generation, shared

struct FixedController {
  enum class Kind { kBaseline, kParams, kFront, kChromosome };
  Kind kind = Kind::kBaseline;
  std::string path;    // params file or front file (resolved against the experiment file)
  std::string member;  // front member: an id, "most-damage-done" or "most-survival"
  std::string bits;    // chromosome
};

struct ExperimentSpec {
  std::string file;
  std::string name;
  std::string description;
  int evolving_side = 0;  // 0 player, 1 opponent
  std::vector<std::string> scenarios;
  FixedController fixed;
  Placements placements = Placements::kOnce;
  std::uint64_t placement_seed = 0;  // kShared only
  int tick_limit = 0;                // 0: world.yaml's
  int population = 0;
  int generations = 0;
  double crossover_probability = 0;
  double mutation_probability = 0;
};

ExperimentSpec load_experiment(const std::string& path);

}  // namespace micro3d
