#pragma once
// The co-evolution file's choices of how opponents are drawn
// (loaders/coevolution_spec.hpp reads them; nsga2/opponent_selection.hpp
// draws by them): the types live here, below both, so the loader needs
// nothing from evolve/.
#include "base/enum_names.hpp"

namespace micro3d {

enum class Sampling {
  kShared,  // Rosin and Belew 1997: opponents that beat many, and different, members
  kRandom,  // uniform, without replacement
};
inline constexpr EnumNames<Sampling, 2> kSamplingNames{
    {{Sampling::kShared, "shared"}, {Sampling::kRandom, "random"}}};

enum class HallOfFameChoice {
  kUniform,  // Rosin and Belew 1997: uniform among all earlier champions
  kLatest,   // the most recent champions
};
inline constexpr EnumNames<HallOfFameChoice, 2> kHallOfFameChoiceNames{
    {{HallOfFameChoice::kUniform, "uniform"}, {HallOfFameChoice::kLatest, "latest"}}};

}  // namespace micro3d
