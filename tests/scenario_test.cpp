// Scenario geometry: clumps fill a ball, clouds a thin shell; counts, side
// order and seeding.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

GroupSpec group(int side, Shape shape, double radius, int count, double half_width = 0) {
  GroupSpec g;
  g.side = side;
  g.unit_type = 0;
  g.count = count;
  g.shape = shape;
  g.center = Eigen::Vector3d(5000, 5000, 500);
  g.radius = radius;
  g.shell_half_width = half_width;
  return g;
}

TEST(Scenario, ClumpFillsTheBallUniformly) {
  ScenarioSpec sc{
      "t", {group(kPlayer, Shape::kClump, 400, 4000), group(kOpponent, Shape::kClump, 10, 1)}};
  const auto units = place_units(sc, 3);
  double sum = 0, max_r = 0;
  int inner = 0;
  for (const auto& u : units) {
    if (u.side != kPlayer) continue;
    const double r = (u.position - Eigen::Vector3d(5000, 5000, 500)).norm();
    max_r = std::max(max_r, r);
    sum += r;
    inner += r < 200;  // the inner half radius holds 1/8 of a uniform ball
  }
  EXPECT_LE(max_r, 400.0);
  EXPECT_GT(max_r, 390.0);
  EXPECT_NEAR(sum / 4000, 300.0, 6.0);  // mean radius of a uniform ball: 3R/4
  EXPECT_NEAR(inner / 4000.0, 0.125, 0.015);
}

TEST(Scenario, CloudIsAShellOfTheGivenThickness) {
  ScenarioSpec sc{
      "t", {group(kPlayer, Shape::kClump, 10, 1), group(kOpponent, Shape::kCloud, 400, 3000, 10)}};
  const auto units = place_units(sc, 9);
  double lo = 1e9, hi = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& u : units) {
    if (u.side != kOpponent) continue;
    const Eigen::Vector3d off = u.position - Eigen::Vector3d(5000, 5000, 500);
    lo = std::min(lo, off.norm());
    hi = std::max(hi, off.norm());
    mean += off / 3000.0;
  }
  EXPECT_GE(lo, 390.0);
  EXPECT_LE(hi, 410.0);
  EXPECT_LT(lo, 392.0);  // spread over the shell, not on one sphere
  EXPECT_GT(hi, 408.0);
  EXPECT_LT(mean.norm(), 20.0);  // all around the centre
}

TEST(Scenario, CountsSidesAndOrder) {
  const SimConfig& c = test::paper_config();
  for (const char* name : {"clump-vs-clump", "zealot-cloud", "vulture-cloud", "random"}) {
    const auto units = place_units(find_scenario(c, name), 1);
    ASSERT_EQ(units.size(), 33u) << name;
    for (int i = 0; i < 33; ++i) {
      EXPECT_EQ(units[i].side, i < 3 ? kPlayer : kOpponent) << name;
      EXPECT_EQ(c.units[units[i].unit_type].name, i < 3 ? "FVulture" : "FZealot") << name;
      EXPECT_NEAR(units[i].heading.norm(), 1.0, 1e-12);
    }
  }
}

TEST(Scenario, TrainingScenariosHaveThePapersGeometry) {
  const SimConfig& c = test::paper_config();
  const auto cvc = place_units(find_scenario(c, "clump-vs-clump"), 4);
  for (int i = 0; i < 33; ++i) {
    const Eigen::Vector3d centre =
        i < 3 ? Eigen::Vector3d(4000, 5000, 500) : Eigen::Vector3d(6000, 5000, 500);
    EXPECT_LE((cvc[i].position - centre).norm(), 400.0);
  }
  const Eigen::Vector3d mid(5000, 5000, 500);
  const auto zc = place_units(find_scenario(c, "zealot-cloud"), 4);
  for (int i = 0; i < 33; ++i) {
    const double r = (zc[i].position - mid).norm();
    if (i < 3)
      EXPECT_LE(r, 100.0);
    else
      EXPECT_NEAR(r, 400.0, 10.0);
  }
  const auto vc = place_units(find_scenario(c, "vulture-cloud"), 4);
  for (int i = 0; i < 33; ++i) {
    const double r = (vc[i].position - mid).norm();
    if (i < 3)
      EXPECT_NEAR(r, 400.0, 10.0);
    else
      EXPECT_LE(r, 200.0);
  }
}

TEST(Scenario, SameSeedSamePlacementOtherSeedOther) {
  const ScenarioSpec& sc = find_scenario(test::paper_config(), "random");
  const auto a = place_units(sc, 77), b = place_units(sc, 77), c = place_units(sc, 78);
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].heading, b[i].heading);
    differing += a[i].position != c[i].position;
  }
  EXPECT_EQ(differing, 33);
}

TEST(Scenario, FixedHeadingIsUsedNormalised) {
  GroupSpec g = group(kPlayer, Shape::kClump, 100, 5);
  g.random_heading = false;
  g.heading = Eigen::Vector3d(0, 3, 4);
  ScenarioSpec sc{"t", {g, group(kOpponent, Shape::kClump, 10, 1)}};
  for (const auto& u : place_units(sc, 1))
    if (u.side == kPlayer) {
      EXPECT_TRUE(u.heading.isApprox(Eigen::Vector3d(0, 0.6, 0.8)));
    }
}

TEST(Scenario, CubeFillsTheCubeUniformly) {
  ScenarioSpec sc;
  GroupSpec cube = group(kPlayer, Shape::kCube, 0, 2000);
  cube.half_side = 100;
  sc.groups = {cube, group(kOpponent, Shape::kClump, 10, 1)};
  int corners = 0;
  for (const auto& u : place_units(sc, 3)) {
    if (u.side != kPlayer) continue;
    const Eigen::Vector3d d = u.position - cube.center;
    EXPECT_LE(d.cwiseAbs().maxCoeff(), 100.0);
    corners += d.norm() > 100;  // outside the inscribed ball: about 48%
  }
  EXPECT_GT(corners, 850);
  EXPECT_LT(corners, 1050);
}

TEST(Scenario, SpreadHasIntegerRadiiAndLatticeDirections) {
  ScenarioSpec sc;
  GroupSpec spread = group(kOpponent, Shape::kSpread, 500, 500, 10);
  spread.centre_on_ground = true;
  sc.groups = {group(kPlayer, Shape::kClump, 10, 1), spread};
  const Eigen::Vector3d centre(5000, 5000, 0);
  for (const auto& u : place_units(sc, 5)) {
    if (u.side != kOpponent) continue;
    const Eigen::Vector3d d = u.position - centre;
    const double r = d.norm();
    if (r == 0) continue;  // FastEcslent's zero lattice vector: at the centre
    EXPECT_GE(r, 491 - 1e-9);
    EXPECT_LE(r, 510 + 1e-9);
    EXPECT_NEAR(r, std::round(r), 1e-9);
    // The direction is an integer vector of [-9, 10]^3 normalised: some
    // multiple 1..17 of it (a component's magnitude) is integral.
    const Eigen::Vector3d u3 = d / r;
    bool lattice = false;
    for (int n = 1; n <= 18 && !lattice; ++n) {
      const double s = n / u3.cwiseAbs().maxCoeff();
      const Eigen::Vector3d v = u3 * s;
      lattice = (v - v.array().round().matrix()).cwiseAbs().maxCoeff() < 1e-6;
    }
    EXPECT_TRUE(lattice);
  }
}

}  // namespace
}  // namespace micro3d
