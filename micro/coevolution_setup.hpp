#pragma once
// Turns a co-evolution experiment file (loaders/coevolution_spec.hpp) and
// the simulator configuration into the micro game, the co-evolution's
// settings and the effective configuration of run.yaml.
#include <cstdint>
#include <string>
#include <vector>

#include "loaders/coevolution_spec.hpp"
#include "loaders/sim_config.hpp"
#include "micro/micro_game.hpp"
#include "nsga2/coevolution.hpp"

namespace micro3d {

// The configuration blocks of a co-evolution run.yaml (run_yaml.hpp).
inline const std::vector<std::string> kCoevolutionBlocks = {"coevolution", "opponents",
                                                            "populations", "simulator"};

// Throws InputError naming the experiment file for an unknown scenario or
// scenarios that give a side different compositions.
MicroGameSpec make_game_spec(const SimConfig& sim, const CoevolutionSpec& spec, std::uint64_t seed,
                             int threads);

CoevolutionSettings coevolution_settings(const CoevolutionSpec& spec);

// Everything that decides a run's results except the seed and the number of
// generations: two runs may be joined by --resume only when these texts
// are equal.
std::string coevolution_config_yaml(const SimConfig& sim, const CoevolutionSpec& spec,
                                    const MicroGameSpec& game);

}  // namespace micro3d
