#pragma once
// The union of several runs' fronts and its non-dominated set: the paper's
// U0 / U74 and P0 / P74, for any problem (objectives maximised).
#include <vector>

#include "evolve/nsga2.hpp"

namespace micro3d {

// The members of `all` no other member dominates, each objective vector once
// (the first member with it), sorted by the first objective ascending, then
// by the others descending.
std::vector<Individual> nondominated_set(const std::vector<Individual>& all);

}  // namespace micro3d
