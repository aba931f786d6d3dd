#pragma once
// A co-evolution experiment (configs/experiments/coevolution.yaml,
// docs/COEVOLUTION.md): the training scenarios, the placements, each side's
// NSGA-II settings and the opponents each side is tested against. Read
// strictly: an unknown key, a missing one or a value out of range is one
// line naming the file, line, column and key.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "loaders/experiment_spec.hpp"
#include "nsga2/opponent_choices.hpp"

namespace micro3d {

struct CoevolutionSideSpec {
  int population = 0;
  double crossover_probability = 0;
  double mutation_probability = 0;  // per bit
};

struct CoevolutionSpec {
  std::string file;
  std::string name;
  std::string description;
  std::vector<std::string> scenarios;
  Placements placements = Placements::kShared;
  std::uint64_t placement_seed = 0;  // kShared only
  int tick_limit = 0;                // 0: world.yaml's
  int generations = 0;
  int sample = 0;  // opponents from the other population
  Sampling sampling = Sampling::kShared;
  int hall_of_fame = 0;  // opponents from the other side's hall of fame
  HallOfFameChoice hall_of_fame_choice = HallOfFameChoice::kUniform;
  std::array<CoevolutionSideSpec, 2> sides;  // player, opponent
};

CoevolutionSpec load_coevolution(const std::string& path);

}  // namespace micro3d
