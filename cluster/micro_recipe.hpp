#pragma once
// A recipe: what a worker rank needs to rebuild a micro problem or game
// exactly as rank 0 built it, without reading a file (there may be no shared
// file system, and workers never see the command's paths). It carries the
// configuration texts rank 0 read (world, units, scenarios, baseline),
// parsed on the worker by the same loaders, and what make_problem_spec /
// make_game_spec resolved from the experiment: the tick limit, the
// scenarios by name, the compositions, the placements' seed and rule, and
// the fixed controller as its exact parameter file (controller_writer: the
// same bits back). Specs come only from those two functions, from `sim`;
// a spec changed by hand afterwards would not survive the trip, which the
// MPI tests (byte-identical runs with and without MPI) would show.
#include <vector>

#include "cluster/wire.hpp"
#include "loaders/sim_config.hpp"
#include "micro/micro_game.hpp"
#include "micro/micro_problem.hpp"

namespace micro3d::cluster {

std::vector<char> problem_recipe(const SimConfig& sim, const MicroProblemSpec& spec);
std::vector<char> game_recipe(const SimConfig& sim, const MicroGameSpec& spec);

// The spec again, with `threads` evaluation threads.
MicroProblemSpec problem_from_recipe(ByteReader& in, int threads);
MicroGameSpec game_from_recipe(ByteReader& in, int threads);

}  // namespace micro3d::cluster
