#pragma once
// The paper's operators: two-point crossover and bit-flip mutation.
#include "evolve/problem.hpp"
#include "sim/rng.hpp"

namespace micro3d {

// With probability `p`, swaps the segment between two distinct cut points
// drawn uniformly from 1..L-1 (so both children keep at least one bit of
// each parent at the ends); otherwise the children are copies.
void two_point_crossover(Genome& a, Genome& b, double p, Rng& rng);

// Flips each bit independently with probability `p` (to within 2^-32).
void bit_flip_mutation(Genome& g, double p, Rng& rng);

// Tournament of two distinct individuals: the lower rank wins, then the
// larger crowding distance, then the first drawn.
int crowded_tournament(const std::vector<int>& rank, const std::vector<double>& crowding, Rng& rng);

}  // namespace micro3d
