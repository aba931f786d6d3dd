// The operators, measured: crossover and mutation rates, what crossover
// exchanges, and the crowded tournament's preferences.
#include <gtest/gtest.h>

#include <cmath>

#include "nsga2/variation.hpp"

namespace micro3d {
namespace {

TEST(Crossover, HappensAtItsRateAndSwapsOneInnerSegment) {
  Rng rng(1);
  const int trials = 20000, n = 226;
  int crossed = 0;
  for (int t = 0; t < trials; ++t) {
    Genome a(n, 0), b(n, 1);
    two_point_crossover(a, b, 0.9, rng);
    // Children are complementary; a holds b's bits on one run [cut1, cut2).
    int first = -1, last = -1, ones = 0;
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(a[i] + b[i], 1);
      if (a[i]) {
        if (first < 0) first = i;
        last = i;
        ++ones;
      }
    }
    if (ones == 0) continue;
    ++crossed;
    EXPECT_EQ(last - first + 1, ones);  // one contiguous segment
    EXPECT_GE(first, 1);                // never the whole string
    EXPECT_LE(last, n - 2);
  }
  const double p = static_cast<double>(crossed) / trials;
  EXPECT_NEAR(p, 0.9, 5 * std::sqrt(0.9 * 0.1 / trials));
}

TEST(Crossover, CutPointsAreUniform) {
  Rng rng(2);
  const int n = 10, trials = 90000;
  std::vector<int> starts(n, 0);
  for (int t = 0; t < trials; ++t) {
    Genome a(n, 0), b(n, 1);
    two_point_crossover(a, b, 1.0, rng);
    for (int i = 0; i < n; ++i)
      if (a[i]) {
        ++starts[i];
        break;
      }
  }
  // Pairs {c1 < c2} of 1..9 are uniform: the segment starts at c1 = s with
  // probability (9 - s) / 36.
  for (int s = 1; s < n - 1; ++s) {
    const double p = (9.0 - s) / 36.0;
    EXPECT_NEAR(starts[s] / static_cast<double>(trials), p, 5 * std::sqrt(p * (1 - p) / trials))
        << s;
  }
  EXPECT_EQ(starts[0], 0);
}

TEST(Mutation, FlipsEachBitAtItsRate) {
  Rng rng(3);
  const int n = 226, trials = 4000;
  long flips = 0;
  std::vector<int> per_position(n, 0);
  for (int t = 0; t < trials; ++t) {
    Genome g(n, 0);
    bit_flip_mutation(g, 0.05, rng);
    for (int i = 0; i < n; ++i) flips += g[i], per_position[i] += g[i];
  }
  const double total = static_cast<double>(n) * trials;
  EXPECT_NEAR(flips / total, 0.05, 5 * std::sqrt(0.05 * 0.95 / total));
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(per_position[i] / static_cast<double>(trials), 0.05, 0.02) << i;
  Genome ones(n, 1);
  bit_flip_mutation(ones, 1.0, rng);
  for (auto b : ones) EXPECT_EQ(b, 0);
  Genome kept(n, 1);
  bit_flip_mutation(kept, 0.0, rng);
  for (auto b : kept) EXPECT_EQ(b, 1);
}

TEST(Tournament, LowerRankThenLargerCrowdingWins) {
  Rng rng(4);
  // Individual 0 beats everyone on rank; among the others 2 has the most crowding.
  const std::vector<int> rank = {0, 1, 1, 1};
  const std::vector<double> crowding = {0.1, 0.5, 2.0, 0.5};
  std::vector<int> wins(4, 0);
  const int calls = 15000, trials = 4 * calls;
  for (int t = 0; t < calls; ++t)
    for (const int w : tournament_winners(rank, crowding, 4, rng)) ++wins[w];
  // Each tournament's pair is uniform over the 12 ordered pairs of distinct
  // individuals. 0 wins every tournament it is drawn in: probability 1/2.
  EXPECT_NEAR(wins[0] / double(trials), 0.5, 0.01);
  // 2 wins when drawn without 0: 2 of the 12 ordered pairs plus (2,1),(2,3),(1,2),(3,2) -> 4/12.
  EXPECT_NEAR(wins[2] / double(trials), 4.0 / 12, 0.01);
  // 1 and 3 tie with each other: the first drawn wins, so 1/12 each.
  EXPECT_NEAR(wins[1] / double(trials), 1.0 / 12, 0.01);
  EXPECT_NEAR(wins[3] / double(trials), 1.0 / 12, 0.01);
}

TEST(Tournament, DrawsTwoDistinctIndividuals) {
  Rng rng(5);
  const std::vector<int> rank = {1, 0};
  const std::vector<double> crowding = {0, 0};
  for (const int w : tournament_winners(rank, crowding, 1000, rng)) EXPECT_EQ(w, 1);
  // Odd n: a tournament that straddles two permutations still pits two
  // individuals, so the worst one (2) never wins.
  for (int t = 0; t < 1000; ++t)
    for (const int w : tournament_winners({0, 0, 1}, {0, 0, 0}, 4, rng)) ASSERT_NE(w, 2);
}

TEST(Tournament, EveryIndividualEntersExactlyTwoOfNTournaments) {
  // Strict order 0 < 1 < ... < n-1: the best enters two tournaments and wins
  // both, the worst never wins, in every generation (independent uniform
  // draws would give the best 0 to 5+ wins and skip e^-2 of the population).
  Rng rng(6);
  const int n = 50;
  std::vector<int> rank(n);
  for (int i = 0; i < n; ++i) rank[i] = i;
  const std::vector<double> crowding(n, 0);
  for (int t = 0; t < 500; ++t) {
    std::vector<int> wins(n, 0);
    for (const int w : tournament_winners(rank, crowding, n, rng)) ++wins[w];
    ASSERT_EQ(wins[0], 2);
    ASSERT_EQ(wins[n - 1], 0);
    for (int i = 0; i < n; ++i) ASSERT_LE(wins[i], 2) << i;  // nobody enters a third
  }
}

TEST(PerVariableCrossover, CrossesEachVariableOnItsOwn) {
  Rng rng(7);
  const std::vector<int> lengths = {30, 30, 5, 1};
  const int n = 66, trials = 20000;
  std::vector<int> crossed(lengths.size(), 0), first_bit(lengths.size(), 0);
  for (int t = 0; t < trials; ++t) {
    Genome a(n, 0), b(n, 1);
    per_variable_crossover(a, b, lengths, 0.6, rng);
    int start = 0;
    for (std::size_t v = 0; v < lengths.size(); ++v) {
      // Within a variable, a holds b's bits on one contiguous run.
      int first = -1, last = -1, ones = 0;
      for (int i = start; i < start + lengths[v]; ++i) {
        ASSERT_EQ(a[i] + b[i], 1);
        if (a[i]) {
          if (first < 0) first = i;
          last = i, ++ones;
        }
      }
      if (ones > 0) {
        ++crossed[v];
        EXPECT_EQ(last - first + 1, ones);
        first_bit[v] += a[start];
      }
      start += lengths[v];
    }
  }
  for (std::size_t v = 0; v < lengths.size(); ++v) {
    EXPECT_NEAR(crossed[v] / double(trials), 0.6, 5 * std::sqrt(0.24 / trials)) << v;
    // Cuts uniform over the (L + 1) L / 2 pairs of 0..L: the first bit is
    // exchanged when the lower cut is 0, in L of them: 2 / (L + 1).
    const double p0 = 2.0 / (lengths[v] + 1);
    EXPECT_NEAR(first_bit[v] / double(crossed[v]), p0, 5 * std::sqrt(p0 * (1 - p0) / crossed[v]))
        << v;
  }
}

}  // namespace
}  // namespace micro3d
