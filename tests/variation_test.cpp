// The operators, measured: crossover and mutation rates, what crossover
// exchanges, and the crowded tournament's preferences.
#include <gtest/gtest.h>

#include <cmath>

#include "evolve/variation.hpp"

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
  const int trials = 60000;
  for (int t = 0; t < trials; ++t) ++wins[crowded_tournament(rank, crowding, rng)];
  // 0 wins every tournament it is drawn in: probability 1/2.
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
  for (int t = 0; t < 1000; ++t) EXPECT_EQ(crowded_tournament(rank, crowding, rng), 1);
}

}  // namespace
}  // namespace micro3d
