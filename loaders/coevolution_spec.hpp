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

#include "base/enum_names.hpp"
#include "loaders/experiment_spec.hpp"

namespace micro3d {

// The file's words for how opponents are drawn. The engine has its own
// (nsga2/opponent_choices.hpp); micro/coevolution_setup maps these onto
// them, so the reader of a configuration needs nothing from the engine.
enum class OpponentSampling {
  kShared,  // opponents that beat many, and different, members
  kRandom,  // uniform, without replacement
};
inline constexpr EnumNames<OpponentSampling, 2> kOpponentSamplingNames{
    {{OpponentSampling::kShared, "shared"}, {OpponentSampling::kRandom, "random"}}};

enum class HallOfFameDraw {
  kUniform,  // uniform among all earlier champions
  kLatest,   // the most recent champions
};
inline constexpr EnumNames<HallOfFameDraw, 2> kHallOfFameDrawNames{
    {{HallOfFameDraw::kUniform, "uniform"}, {HallOfFameDraw::kLatest, "latest"}}};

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
  OpponentSampling sampling = OpponentSampling::kShared;
  int hall_of_fame = 0;  // opponents from the other side's hall of fame
  HallOfFameDraw hall_of_fame_choice = HallOfFameDraw::kUniform;
  std::array<CoevolutionSideSpec, 2> sides;  // player, opponent
};

CoevolutionSpec load_coevolution(const std::string& path);

}  // namespace micro3d
