#pragma once
// How a co-evolution draws each member's opponents
// (nsga2/opponent_selection.hpp draws by them). The configuration file has
// its own words for them (loaders/coevolution_spec.hpp), mapped onto these by
// micro/coevolution_setup: the engine knows no file.

namespace micro3d {

enum class Sampling {
  kShared,  // Rosin and Belew 1997: opponents that beat many, and different, members
  kRandom,  // uniform, without replacement
};

enum class HallOfFameChoice {
  kUniform,  // Rosin and Belew 1997: uniform among all earlier champions
  kLatest,   // the most recent champions
};

}  // namespace micro3d
