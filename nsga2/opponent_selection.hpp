#pragma once
// Choosing the opponents a population is tested against in competitive
// co-evolution (docs/COEVOLUTION.md): a sample of the other population,
// drawn by Rosin and Belew's shared sampling or uniformly, and members of
// the other side's hall of fame, the most recent or drawn uniformly. Pure
// functions of their inputs (and of the generator passed), so they are
// tested on constructed outcomes.
#include <cstdint>
#include <span>
#include <vector>

#include "base/rng.hpp"
#include "nsga2/opponent_choices.hpp"

namespace micro3d {

// Rosin and Belew's shared sampling. Candidate c beat the members
// beaten[c] (ids of the population under test, from the previous
// generation's games). Chooses `count` distinct candidates greedily: each
// time the one with the largest sum, over the members it beat, of
// 1 / (1 + the number of candidates already chosen that beat that member);
// ties go to the candidate earliest in `priority` (a permutation of the
// candidates' indices). Returns the chosen indices in order of choice.
std::vector<int> shared_sample(const std::vector<std::vector<std::uint64_t>>& beaten, int count,
                               std::span<const int> priority);

// `count` distinct indices of [0, n), uniform (a partial Fisher-Yates
// shuffle of 0..n-1 drawing rng.below), in order of drawing.
std::vector<int> uniform_sample(int n, int count, Rng& rng);

// `count` of the hall of fame's `size` entries (oldest first): the last
// `count`, or `count` uniformly; fewer when the hall is smaller. Returned
// ascending.
std::vector<int> hall_of_fame_sample(int size, int count, HallOfFameChoice choice, Rng& rng);

}  // namespace micro3d
