#pragma once
// The variation operators. Bit strings: the paper's two-point crossover and
// bit-flip mutation. Real vectors: Deb and Agrawal's simulated binary
// crossover (SBX) and Deb's polynomial mutation, both in their bounded form
// (the spread of a child shrinks near a bound, so no child leaves the box),
// as Deb et al. 2002 and pagmo2's nsga2 use them. Selection: the crowded
// tournament.
#include <span>
#include <vector>

#include "base/rng.hpp"
#include "nsga2/problem.hpp"

namespace micro3d {

// With probability `p`, swaps the segment between two distinct cut points
// drawn uniformly from 1..L-1 (so both children keep at least one bit of
// each parent at the ends); otherwise the children are copies.
void two_point_crossover(Genome& a, Genome& b, double p, Rng& rng);

// Two-point crossover inside each of the consecutive substrings of the given
// lengths (one per variable), each crossed with probability `p` on its own:
// the part between two distinct cut points drawn uniformly from 0..length
// is swapped (a cut at a substring's end is a real cut, the string goes on).
// Deb et al.'s NSGA-II code crosses binary variables so.
void per_variable_crossover(Genome& a, Genome& b, std::span<const int> lengths, double p, Rng& rng);

// Flips each bit independently with probability `p` (to within 2^-32).
void bit_flip_mutation(Genome& g, double p, Rng& rng);

// SBX on the parents `a` and `b`, replaced by the children. With
// probability `p` the pair is crossed: then each variable whose parents
// differ is, with probability 1/2, replaced by the two children
// c = (y1 + y2 -+ beta (y2 - y1)) / 2 (y1 < y2 the parents' values), beta
// drawn from the spread distribution of index `eta` (larger: children nearer
// their parents), truncated on each side so that the child stays within
// [lower, upper]; which child goes to `a` is a coin toss. Without crossing
// the children are copies.
void sbx_crossover(RealVector& a, RealVector& b, const Bounds& bounds, double p, double eta,
                   Rng& rng);

// Mutates each variable independently with probability `p`: y moves by
// delta (upper - lower), delta in [-(y - lower), upper - y] / (upper - lower)
// drawn from the polynomial distribution of index `eta` (mean |delta| about
// 1 / (eta + 2) far from the bounds), so y stays within the box.
void polynomial_mutation(RealVector& x, const Bounds& bounds, double p, double eta, Rng& rng);

// The winners of `count` crowded binary tournaments among the n = rank.size()
// individuals: in each, the lower rank wins, then the larger crowding
// distance, then the first dealt. Entrants are dealt two by two from random
// permutations of 0..n-1, a new one when one runs out (as Deb's NSGA-II code
// and pagmo2 do): each tournament pits two distinct individuals, uniform
// over pairs, and with n tournaments and an even n every individual enters
// exactly two, so none is left out of selection by chance.
std::vector<int> tournament_winners(const std::vector<int>& rank,
                                    const std::vector<double>& crowding, int count, Rng& rng);

}  // namespace micro3d
