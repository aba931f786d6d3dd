// The influence map against hand-computed cases and a brute-force reference,
// and the target rule (lowest cell, ties to the centroid, then lowest index).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "base/rng.hpp"
#include "sim/influence_map.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using Cell = std::array<int, 3>;

// The shipped world's clock and cells in a 10000 x 10000 x 1000 box: the
// cell arithmetic below is written for a grid with its corner at the origin.
const WorldSpec& world() {
  static const WorldSpec w = [] {
    WorldSpec w = test::paper_config().world;
    w.min = {0, 0, 0};
    w.max = {10000, 10000, 1000};
    return w;
  }();
  return w;
}

Eigen::Vector3d center_of(const Cell& c) {
  return Eigen::Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5) * 100.0;
}

TEST(InfluenceMap, GridIsOneHundredByOneHundredByTen) {
  InfluenceMap map(world());
  EXPECT_EQ(map.dims(), (Cell{100, 100, 10}));
  EXPECT_EQ(map.cell_of({0, 0, 0}), (Cell{0, 0, 0}));
  EXPECT_EQ(map.cell_of({10000, 10000, 1000}),
            (Cell{99, 99, 9}));  // the far faces belong to the last cells
  EXPECT_EQ(map.cell_of({150, 250, 999}), (Cell{1, 2, 9}));
}

TEST(InfluenceMap, OneSourceFollowsThePaperFormula) {
  InfluenceMap map(world());
  // I_s = 0.5 * 1 + 0.25 * 0.5 + 1 = 1.625, I_d = 0.25 I_s = 0.40625.
  map.build({{center_of({50, 50, 5}), 1.0, 0.5}}, {2, 0.25, 0.5, 0.25, 1.0});
  EXPECT_DOUBLE_EQ(map.value({50, 50, 5}), 1.625);
  EXPECT_DOUBLE_EQ(map.value({51, 50, 5}), 1.625 - 0.40625);
  EXPECT_DOUBLE_EQ(map.value({49, 51, 4}), 1.625 - 0.40625);  // a corner neighbour: distance 1
  EXPECT_DOUBLE_EQ(map.value({52, 48, 6}), 1.625 - 2 * 0.40625);
  EXPECT_DOUBLE_EQ(map.value({50, 50, 7}), 1.625 - 2 * 0.40625);
  EXPECT_TRUE(map.covered({52, 52, 7}));
  EXPECT_FALSE(map.covered({53, 50, 5}));
  EXPECT_EQ(map.value({53, 50, 5}), 0.0);
  EXPECT_FALSE(map.covered({50, 50, 8}));
}

TEST(InfluenceMap, ValuesAreNotClampedAtZero) {
  InfluenceMap map(world());
  // I_f = 1: distance 2 gives I_s - 2 I_s = -I_s.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}}, {3, 1.0, 1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(map.value({50, 50, 5}), 1.0);
  EXPECT_DOUBLE_EQ(map.value({51, 50, 5}), 0.0);
  EXPECT_TRUE(map.covered({51, 50, 5}));
  EXPECT_DOUBLE_EQ(map.value({52, 50, 5}), -1.0);
  EXPECT_DOUBLE_EQ(map.value({53, 50, 5}), -2.0);
}

TEST(InfluenceMap, OverlappingSourcesAdd) {
  InfluenceMap map(world());
  // Two sources two cells apart, r = 2, I_s = 2 (w3), I_f = 0.5.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}, {center_of({52, 50, 5}), 1.0, 0.0}},
            {2, 0.5, 0.0, 0.0, 2.0});
  EXPECT_DOUBLE_EQ(map.value({51, 50, 5}), 1.0 + 1.0);  // distance 1 from both
  EXPECT_DOUBLE_EQ(map.value({50, 50, 5}), 2.0 + 0.0);  // 0 from one, 2 from the other
  EXPECT_DOUBLE_EQ(map.value({54, 50, 5}), 0.0);        // distance 2 from the second only
  EXPECT_TRUE(map.covered({54, 50, 5}));
  EXPECT_FALSE(map.covered({55, 50, 5}));
}

TEST(InfluenceMap, HealthAndCooldownWeightTheStart) {
  InfluenceMap map(world());
  map.build({{center_of({10, 10, 1}), 0.25, 0.75}}, {0, 0.0, 0.8, 0.4, 0.5});
  EXPECT_NEAR(map.value({10, 10, 1}), 0.8 * 0.25 + 0.4 * 0.75 + 0.5, InfluenceMap::kResolution);
  EXPECT_FALSE(map.covered({11, 10, 1}));  // r = 0: only the source's own cell
}

TEST(InfluenceMap, LowestCellPicksTheMinimum) {
  InfluenceMap map(world());
  // I_f = 1, r = 3: the farthest ring is lowest (-2 I_s); the centroid far
  // along +x picks the cell of that ring nearest to it.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}}, {3, 1.0, 1.0, 0.0, 0.0});
  const int cell = map.lowest_cell(Eigen::Vector3d(9000, 5050, 550));
  EXPECT_EQ(cell, map.linear_index({53, 50, 5}));
  EXPECT_TRUE(map.cell_center(cell).isApprox(center_of({53, 50, 5})));
}

TEST(InfluenceMap, TiesGoToTheCellNearestTheCentroidThenTheLowestIndex) {
  InfluenceMap map(world());
  // I_f = 0: every covered cell has the same value.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}}, {2, 0.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(map.lowest_cell(center_of({50, 50, 5})), map.linear_index({50, 50, 5}));
  EXPECT_EQ(map.lowest_cell(center_of({40, 50, 5})), map.linear_index({48, 50, 5}));
  // Two covered cells equidistant from the centroid: the lower index wins.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}, {center_of({52, 50, 5}), 1.0, 0.0}},
            {0, 0.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(map.lowest_cell(center_of({51, 50, 5})), map.linear_index({50, 50, 5}));
}

TEST(InfluenceMap, NoSourcesNoTarget) {
  InfluenceMap map(world());
  map.build({}, {2, 0.5, 0.5, 0.5, 1.0});
  EXPECT_EQ(map.lowest_cell({5000, 5000, 500}), -1);
}

TEST(InfluenceMap, SourcesAtTheWorldsCornersAreClipped) {
  InfluenceMap map(world());
  map.build({{{0, 0, 0}, 1.0, 0.0}, {{10000, 10000, 1000}, 1.0, 0.0}}, {8, 0.1, 0.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(map.value({0, 0, 0}), 1.0);
  EXPECT_NEAR(map.value({8, 8, 8}), 1.0 - 8 * 0.1, 1e-10);
  EXPECT_NEAR(map.value({91, 99, 9}), 1.0 - 8 * 0.1, 1e-10);
  EXPECT_FALSE(map.covered({9, 0, 0}));
  EXPECT_GE(map.lowest_cell({5000, 5000, 500}), 0);
}

// Brute force over the whole grid in double precision.
struct Reference {
  std::vector<double> value;
  std::vector<int> count;
};

Reference brute_force(const InfluenceMap& map, const std::vector<InfluenceSource>& sources,
                      const InfluenceMapParams& p) {
  const Cell d = map.dims();
  Reference ref{std::vector<double>(d[0] * d[1] * d[2], 0.0),
                std::vector<int>(d[0] * d[1] * d[2], 0)};
  for (const auto& s : sources) {
    const Cell c = map.cell_of(s.position);
    const double start =
        p.w_health * s.health_fraction + p.w_cooldown * s.cooldown_fraction + p.w_const;
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x) {
          const int cheb = std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])});
          if (cheb > p.radius) continue;
          const int i = map.linear_index({x, y, z});
          ref.value[i] += start - cheb * start * p.falloff;
          ref.count[i] += 1;
        }
  }
  return ref;
}

TEST(InfluenceMap, AgreesWithBruteForceOnRandomCases) {
  Rng rng(2024);
  InfluenceMap map(world());
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(40));
    const bool spread = rng.below(2) == 0;  // exercises both ways of filling a box
    std::vector<InfluenceSource> sources;
    for (int k = 0; k < n; ++k) {
      const double r = spread ? 4000 : 400;
      sources.push_back({Eigen::Vector3d(rng.uniform(5000 - r, 5000 + r),
                                         rng.uniform(5000 - r, 5000 + r), rng.uniform(0, 1000)),
                         rng.uniform(), rng.uniform()});
    }
    const InfluenceMapParams p{static_cast<int>(rng.below(9)), rng.uniform(), rng.uniform(),
                               rng.uniform(), rng.uniform(0, 8)};
    map.build(sources, p);
    const Reference ref = brute_force(map, sources, p);
    const Cell d = map.dims();
    double lowest = INFINITY;
    for (int z = 0; z < d[2]; ++z)
      for (int y = 0; y < d[1]; ++y)
        for (int x = 0; x < d[0]; ++x) {
          const int i = map.linear_index({x, y, z});
          ASSERT_EQ(map.covered({x, y, z}), ref.count[i] > 0) << "trial " << trial;
          ASSERT_NEAR(map.value({x, y, z}), ref.value[i], 1e-9) << "trial " << trial;
          if (ref.count[i] > 0) lowest = std::min(lowest, ref.value[i]);
        }
    const int best = map.lowest_cell({5000, 5000, 500});
    ASSERT_GE(best, 0);
    EXPECT_NEAR(ref.value[best], lowest, 1e-9) << "trial " << trial;
  }
}

// Many cells tie for the lowest value when the sources are alike (the rims
// of their cubes share one value): the winner must be the one a scan of the
// whole grid picks, the nearest centre to the centroid (the same sum, x
// plus (y plus z), of squared offsets) and then the lowest index, wherever
// the centroid is, so that lowest_cell's shortcuts (chunks it skips as too
// far) never change the answer.
TEST(InfluenceMap, ManyTiesGoWhereAScanOfTheWholeGridSays) {
  Rng rng(77);
  InfluenceMap map(world());
  const Cell d = map.dims();
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(30));
    const double spread = trial % 2 == 0 ? 400 : 3000;
    std::vector<InfluenceSource> sources;
    for (int k = 0; k < n; ++k)
      sources.push_back(
          {Eigen::Vector3d(rng.uniform(5000 - spread, 5000 + spread),
                           rng.uniform(5000 - spread, 5000 + spread), rng.uniform(0, 1000)),
           1.0, 0.0});
    // Positive starts with a falloff: the lowest cells are on the rims.
    const InfluenceMapParams p{1 + static_cast<int>(rng.below(8)), 0.1, 1.0, 0.0, 0.5};
    map.build(sources, p);
    const Eigen::Vector3d centroid(rng.uniform(0, 10000), rng.uniform(0, 10000),
                                   rng.uniform(0, 1000));
    double lowest = INFINITY;
    for (int i = 0; i < d[0] * d[1] * d[2]; ++i) {
      const Cell c{i % d[0], i / d[0] % d[1], i / (d[0] * d[1])};
      if (map.covered(c)) lowest = std::min(lowest, map.value(c));
    }
    int best = -1, ties = 0;
    double best_d2 = 0;
    for (int i = 0; i < d[0] * d[1] * d[2]; ++i) {
      const Cell c{i % d[0], i / d[0] % d[1], i / (d[0] * d[1])};
      if (!map.covered(c) || map.value(c) != lowest) continue;
      ++ties;
      const Eigen::Vector3d off = map.cell_center(i) - centroid;
      const double d2 = off.x() * off.x() + (off.y() * off.y() + off.z() * off.z());
      if (best < 0 || d2 < best_d2) best = i, best_d2 = d2;  // i ascends: ties keep the lowest
    }
    ASSERT_GT(ties, 1) << "trial " << trial;
    EXPECT_EQ(map.lowest_cell(centroid), best) << "trial " << trial << ", " << ties << " ties";
  }
}

TEST(InfluenceMap, BothWaysOfFillingGiveIdenticalValues) {
  Rng rng(99);
  InfluenceMap cells(world()), sums(world());
  cells.set_fill_policy(InfluenceMap::FillPolicy::kCells);
  sums.set_fill_policy(InfluenceMap::FillPolicy::kPrefixSums);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<InfluenceSource> sources;
    const int n = 1 + static_cast<int>(rng.below(35));
    for (int k = 0; k < n; ++k)
      sources.push_back(
          {Eigen::Vector3d(rng.uniform(0, 10000), rng.uniform(4000, 6000), rng.uniform(0, 1000)),
           rng.uniform(), rng.uniform()});
    const InfluenceMapParams p{static_cast<int>(rng.below(9)), rng.uniform(), rng.uniform(),
                               rng.uniform(), rng.uniform(0, 8)};
    cells.build(sources, p);
    sums.build(sources, p);
    const Eigen::Vector3d centroid(rng.uniform(0, 10000), 5000, 500);
    ASSERT_EQ(cells.lowest_cell(centroid), sums.lowest_cell(centroid));
    for (int x = 0; x < 100; ++x)
      for (int y = 30; y < 70; ++y)
        for (int z = 0; z < 10; ++z) {
          ASSERT_EQ(cells.value({x, y, z}), sums.value({x, y, z}));
          ASSERT_EQ(cells.covered({x, y, z}), sums.covered({x, y, z}));
        }
  }
}

// Past 1023 sources the counts no longer fit beside the values in one word
// and a separate count array takes over: the same answers.
TEST(InfluenceMap, ManySourcesUseSeparateCountsAndStillAgree) {
  Rng rng(123);
  std::vector<InfluenceSource> sources;
  for (int k = 0; k < 1100; ++k)
    sources.push_back(
        {Eigen::Vector3d(rng.uniform(2000, 8000), rng.uniform(2000, 8000), rng.uniform(0, 1000)),
         rng.uniform(), rng.uniform()});
  const InfluenceMapParams p{3, 0.4, 0.6, 0.3, 2.0};
  InfluenceMap map(world());
  map.build(sources, p);
  for (int trial = 0; trial < 3000; ++trial) {
    const Cell c{static_cast<int>(rng.below(100)), static_cast<int>(rng.below(100)),
                 static_cast<int>(rng.below(10))};
    double expected = 0;
    int count = 0;
    for (const auto& s : sources) {
      const Cell u = map.cell_of(s.position);
      const int cheb =
          std::max({std::abs(c[0] - u[0]), std::abs(c[1] - u[1]), std::abs(c[2] - u[2])});
      if (cheb > p.radius) continue;
      const double start =
          p.w_health * s.health_fraction + p.w_cooldown * s.cooldown_fraction + p.w_const;
      expected += start - cheb * start * p.falloff;
      ++count;
    }
    ASSERT_EQ(map.covered(c), count > 0);
    ASSERT_NEAR(map.value(c), expected, 1e-8);
  }
}

TEST(InfluenceMap, SourceOrderDoesNotChangeAnything) {
  Rng rng(5);
  std::vector<InfluenceSource> sources;
  for (int k = 0; k < 30; ++k)
    sources.push_back(
        {Eigen::Vector3d(rng.uniform(4600, 5400), rng.uniform(4600, 5400), rng.uniform(100, 900)),
         rng.uniform(), rng.uniform()});
  const InfluenceMapParams p{5, 0.3, 0.7, 0.2, 3.1};
  InfluenceMap a(world()), b(world());
  a.build(sources, p);
  std::reverse(sources.begin(), sources.end());
  b.build(sources, p);
  const Eigen::Vector3d centroid(4000, 5000, 500);
  EXPECT_EQ(a.lowest_cell(centroid), b.lowest_cell(centroid));
  for (int x = 40; x < 60; ++x)
    for (int y = 40; y < 60; ++y)
      for (int z = 0; z < 10; ++z) ASSERT_EQ(a.value({x, y, z}), b.value({x, y, z}));
}

TEST(InfluenceMap, EntityOrderTiesGoToTheFirstSourcesCell) {
  InfluenceMap map(world());
  // Two equal sources: their cells tie. By centroid the cell nearest it
  // (the second source's); by FastEcslent's scan the first source's cell,
  // though its linear index is the higher.
  map.build({{center_of({60, 50, 5}), 1.0, 0.0}, {center_of({50, 50, 5}), 1.0, 0.0}},
            {0, 0.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(map.lowest_cell(center_of({50, 50, 5})), map.linear_index({50, 50, 5}));
  EXPECT_EQ(map.lowest_cell_in_source_order(), map.linear_index({60, 50, 5}));
  // One flat cube (I_f = 0): the scan's first cell is its lowest x, altitude
  // and y corner, wherever the centroid is.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}}, {1, 0.0, 1.0, 0.0, 0.0});
  EXPECT_EQ(map.lowest_cell(center_of({60, 60, 9})), map.linear_index({51, 51, 6}));
  EXPECT_EQ(map.lowest_cell_in_source_order(), map.linear_index({49, 49, 4}));
  // A strictly lower cell wins whatever the order: the ring of I_f = 1, r = 1.
  map.build({{center_of({50, 50, 5}), 1.0, 0.0}}, {1, 1.0, 1.0, 0.0, 0.0});
  EXPECT_NE(map.lowest_cell_in_source_order(), map.linear_index({50, 50, 5}));
}

}  // namespace
}  // namespace micro3d
