// Non-dominated sorting, crowding distance (duplicates included) and the 2-D
// hypervolume against hand-worked cases and brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base/rng.hpp"
#include "nsga2/pareto.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

TEST(Dominance, MaximisingEveryObjective) {
  const double a[] = {2, 3}, b[] = {1, 3}, c[] = {2, 3}, d[] = {3, 1};
  EXPECT_TRUE(dominates(a, b, 2));
  EXPECT_FALSE(dominates(b, a, 2));
  EXPECT_FALSE(dominates(a, c, 2));  // equal points do not dominate each other
  EXPECT_FALSE(dominates(a, d, 2));
  EXPECT_FALSE(dominates(d, a, 2));
}

TEST(NondominatedRanks, HandWorkedTwoObjectives) {
  // Points (maximised):    0       1       2       3       4       5       6
  const std::vector<double> f = {5, 1, 1, 5, 3, 3, 2, 2, 4, 0.5, 1, 1, 3, 3};
  const std::vector<int> expected = {0, 0, 0, 1, 1, 2, 0};  // 6 duplicates 2
  EXPECT_EQ(nondominated_ranks(f, 2), expected);
}

TEST(NondominatedRanks, HandWorkedThreeObjectives) {
  const std::vector<double> f = {1, 2, 3, 3, 2, 1, 1, 1, 1, 0, 0, 0, 1, 2, 3};
  const std::vector<int> expected = {0, 0, 1, 2, 0};
  EXPECT_EQ(nondominated_ranks(f, 3), expected);
}

std::vector<int> brute_force_ranks(const std::vector<double>& f, int m) {
  const int n = static_cast<int>(f.size()) / m;
  std::vector<int> rank(n, -1);
  for (int front = 0, assigned = 0; assigned < n; ++front) {
    std::vector<int> now;
    for (int i = 0; i < n; ++i) {
      if (rank[i] >= 0) continue;
      bool dominated = false;
      for (int j = 0; j < n && !dominated; ++j)
        dominated = j != i && rank[j] < 0 && dominates(&f[j * m], &f[i * m], m);
      if (!dominated) now.push_back(i);
    }
    for (int i : now) rank[i] = front;
    assigned += static_cast<int>(now.size());
  }
  return rank;
}

TEST(NondominatedRanks, FastSortsAgreeWithBruteForceIncludingTies) {
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int m = 2 + static_cast<int>(rng.below(2));
    const int n = 1 + static_cast<int>(rng.below(60));
    std::vector<double> f(n * m);
    // Few distinct values: many ties and exact duplicates, as game outcomes have.
    for (auto& v : f) v = static_cast<double>(rng.below(6));
    ASSERT_EQ(nondominated_ranks(f, m), brute_force_ranks(f, m)) << "trial " << trial;
  }
}

TEST(Crowding, BoundariesInfiniteInteriorNormalised) {
  // A front of 4 points on a line: (0, 3), (1, 2), (2, 1), (3, 0).
  const std::vector<double> f = {0, 3, 1, 2, 2, 1, 3, 0};
  const std::vector<int> members = {0, 1, 2, 3};
  const std::vector<double> d = crowding_distances(f, 2, members);
  EXPECT_EQ(d[0], kInf);
  EXPECT_EQ(d[3], kInf);
  EXPECT_DOUBLE_EQ(d[1], 2.0 / 3 + 2.0 / 3);
  EXPECT_DOUBLE_EQ(d[2], 2.0 / 3 + 2.0 / 3);
}

TEST(Crowding, DuplicatesAreOnePointAndNeverNaN) {
  // (0,3) (1,2) (1,2) (1,2) (3,0): the duplicated interior point is computed
  // as one point; its first copy gets the distance, the others 0.
  const std::vector<double> f = {0, 3, 1, 2, 1, 2, 1, 2, 3, 0};
  const std::vector<int> members = {0, 1, 2, 3, 4};
  const std::vector<double> d = crowding_distances(f, 2, members);
  EXPECT_EQ(d[0], kInf);
  EXPECT_EQ(d[4], kInf);
  EXPECT_DOUBLE_EQ(d[1], 1.0 + 1.0);  // neighbours (0,3) and (3,0), range 3
  EXPECT_EQ(d[2], 0.0);
  EXPECT_EQ(d[3], 0.0);
  // Duplicates at a boundary: only the first copy is infinite.
  const std::vector<double> g = {0, 3, 0, 3, 1, 2, 3, 0};
  const std::vector<double> e = crowding_distances(g, 2, std::vector<int>{0, 1, 2, 3});
  EXPECT_EQ(e[0], kInf);
  EXPECT_EQ(e[1], 0.0);
  EXPECT_EQ(e[3], kInf);
  EXPECT_TRUE(std::isfinite(e[2]));
  // All identical: one point, infinite for its first copy only.
  const std::vector<double> h = {1, 1, 1, 1, 1, 1};
  const std::vector<double> k = crowding_distances(h, 2, std::vector<int>{0, 1, 2});
  EXPECT_EQ(k[0], kInf);
  EXPECT_EQ(k[1], 0.0);
  EXPECT_EQ(k[2], 0.0);
}

TEST(Crowding, NoSpreadInAnObjectiveAddsNothing) {
  const std::vector<double> f = {0, 5, 1, 5, 2, 5, 3, 5};  // f2 constant: not a front, but no NaN
  const std::vector<double> d = crowding_distances(f, 2, std::vector<int>{0, 1, 2, 3});
  for (double v : d) EXPECT_FALSE(std::isnan(v));
  EXPECT_DOUBLE_EQ(d[1], 2.0 / 3);
}

TEST(Hypervolume, HandWorked) {
  const double ref[2] = {0, 0};
  EXPECT_DOUBLE_EQ(hypervolume_2d(std::vector<double>{1, 1}, ref), 1.0);
  // Staircase (1, 3), (2, 2), (3, 1): 3 + 2 + 1.
  EXPECT_DOUBLE_EQ(hypervolume_2d(std::vector<double>{1, 3, 2, 2, 3, 1}, ref), 6.0);
  // Dominated and duplicate points add nothing; points not beyond the
  // reference count for nothing.
  EXPECT_DOUBLE_EQ(
      hypervolume_2d(std::vector<double>{1, 3, 2, 2, 3, 1, 1, 1, 2, 2, -1, 5, 4, 0}, ref), 6.0);
  const double shifted[2] = {-1, -1};
  EXPECT_DOUBLE_EQ(hypervolume_2d(std::vector<double>{0, 0}, shifted), 1.0);
  EXPECT_EQ(hypervolume_2d(std::vector<double>{}, ref), 0.0);
}

TEST(Hypervolume, AgreesWithAGridCount) {
  Rng rng(8);
  const double ref[2] = {0, 0};
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> f;
    for (int k = 0; k < 12; ++k)
      f.push_back(static_cast<double>(rng.below(20))),
          f.push_back(static_cast<double>(rng.below(20)));
    // Integer points: count unit cells dominated by some point.
    int cells = 0;
    for (int x = 0; x < 20; ++x)
      for (int y = 0; y < 20; ++y) {
        bool covered = false;
        for (std::size_t i = 0; i < f.size(); i += 2)
          covered = covered || (f[i] >= x + 1 && f[i + 1] >= y + 1);
        cells += covered;
      }
    EXPECT_DOUBLE_EQ(hypervolume_2d(f, ref), cells);
  }
}

// The paper's P from U: three runs' fronts joined, one point repeated
// across runs, one dominated by another run's member.
TEST(FrontUnion, NondominatedSetOfConstructedFronts) {
  auto member = [](std::uint64_t id, double d, double s) {
    Individual i;
    i.id = id;
    i.objectives = {d, s};
    return i;
  };
  const std::vector<Individual> u{
      member(1, 0.2, 0.9), member(2, 0.5, 0.5),                        // run 1
      member(3, 0.5, 0.5), member(4, 0.9, 0.1),  member(5, 0.4, 0.4),  // run 2
      member(6, 0.1, 1.0), member(7, 0.6, 0.45), member(8, 0.2, 0.8)   // run 3
  };
  const std::vector<Individual> p = nondominated_set(u);
  std::vector<std::uint64_t> ids;
  for (const auto& i : p) ids.push_back(i.id);
  // (0.4, 0.4) and (0.2, 0.8) are dominated; (0.5, 0.5) appears once, as
  // its first member; sorted by damage done.
  EXPECT_EQ(ids, (std::vector<std::uint64_t>{6, 1, 2, 7, 4}));
  for (const auto& a : p)
    for (const auto& b : u) EXPECT_FALSE(dominates(b.objectives.data(), a.objectives.data(), 2));
  EXPECT_TRUE(nondominated_set({}).empty());
}

}  // namespace
}  // namespace micro3d
