#pragma once
// The knee of a front, a population's one representative when a single
// member must stand for it (co-evolution's champion of a generation,
// docs/COEVOLUTION.md): after scaling each objective to [0, 1] over the
// front, the member with the largest sum of scaled objectives. For two
// objectives this is the member farthest from the straight line through the
// two extremes (which scale to (0, 1) and (1, 0)) on the side of the ideal
// point: the best-balanced trade-off, and for a concave front still a member
// near its middle rather than the deepest dent. An objective without spread
// adds nothing; ties go to the lowest id (so a one-member front gives it,
// and a front of copies its oldest).
#include <vector>

#include "nsga2/individual.hpp"

namespace micro3d {

// Index in `front` (non-empty, every member with the same number of
// objectives) of its knee. Throws std::invalid_argument for an empty front.
int knee_index(const std::vector<Individual>& front);

}  // namespace micro3d
