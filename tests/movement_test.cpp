// Steering limits: top speed, acceleration, turn rate, climb rate and the
// world's bounds, on one unit driven by a chosen desired direction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/rng.hpp"
#include "sim/movement.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

struct OneUnit {
  SkirmishState s;
  MotionLimits limits;
  WorldSpec world;

  explicit OneUnit(const char* type_name, Eigen::Vector3d p, Eigen::Vector3d heading) {
    const SimConfig& c = test::paper_config();
    world = c.world;
    // A box with walls near the units, whatever configs/world.yaml says.
    world.min = {0, 0, 0};
    world.max = {10000, 10000, 1000};
    const UnitType& t = c.units[find_unit_type(c.units, type_name)];
    const double turn = t.turn_rate * world.dt;
    // These are the 3D-heading law's tests (vertical_law: heading, climb 20
    // units/s, clamped to the box: the default before issue 16); the
    // altitude law's are in mechanics_test.
    world.motion.vertical_law = MotionRules::VerticalLaw::kHeading;
    world.motion.altitude_clamp = MotionRules::AltitudeClamp::kBox;
    limits = {t.max_speed, t.acceleration * world.dt, std::cos(turn), std::sin(turn), 20.0};
    s.unit_count = 1;
    for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
      v->assign(1, 0.0);
    heading.normalize();
    s.px[0] = p.x(), s.py[0] = p.y(), s.pz[0] = p.z();
    s.hx[0] = heading.x(), s.hy[0] = heading.y(), s.hz[0] = heading.z();
  }
  void step(Eigen::Vector3d f) { steer_and_move(s, 0, limits, f.x(), f.y(), f.z(), world); }
  Eigen::Vector3d heading() const { return {s.hx[0], s.hy[0], s.hz[0]}; }
  Eigen::Vector3d position() const { return {s.px[0], s.py[0], s.pz[0]}; }
  Eigen::Vector3d velocity() const { return {s.vx[0], s.vy[0], s.vz[0]}; }
};

TEST(Movement, ReachesTopSpeedInAboutASecondAndNeverExceedsIt) {
  OneUnit u("FVulture", {5000, 5000, 500}, {1, 0, 0});
  int ticks_to_top = -1;
  for (int t = 1; t <= 100; ++t) {
    const Eigen::Vector3d before = u.position();
    u.step({1, 0, 0});
    EXPECT_LE(u.s.speed[0], 64.0 + 1e-12);
    EXPECT_LE((u.position() - before).norm(), 64.0 * 0.1 + 1e-9);
    if (ticks_to_top < 0 && u.s.speed[0] >= 64.0 - 1e-9) ticks_to_top = t;
  }
  EXPECT_EQ(ticks_to_top, 10);  // acceleration 64 units/s^2
  EXPECT_NEAR(u.velocity().x(), 64.0, 1e-9);
}

TEST(Movement, ZealotTopSpeedIsForty) {
  OneUnit u("FZealot", {5000, 5000, 500}, {0, 1, 0});
  for (int t = 0; t < 50; ++t) u.step({0, 1, 0});
  EXPECT_NEAR(u.s.speed[0], 40.0, 1e-9);
}

TEST(Movement, TurnsAtMostTheTurnRatePerTickAndTurnsAroundInASecond) {
  OneUnit u("FVulture", {5000, 5000, 500}, {1, 0, 0});
  const Eigen::Vector3d goal = Eigen::Vector3d(-1, 0.05, 0).normalized();
  const double max_turn = std::numbers::pi * 0.1;  // 180 degrees per second
  int ticks = 0;
  while (u.heading().dot(goal) < 1 - 1e-12 && ticks < 100) {
    const Eigen::Vector3d before = u.heading();
    u.step(goal);
    const double turned = std::acos(std::clamp(before.dot(u.heading()), -1.0, 1.0));
    EXPECT_LE(turned, max_turn + 1e-9);
    EXPECT_NEAR(u.heading().norm(), 1.0, 1e-12);
    ++ticks;
  }
  EXPECT_GE(ticks, 9);
  EXPECT_LE(ticks, 10);
}

TEST(Movement, ExactReversalStillTurns) {
  OneUnit u("FVulture", {5000, 5000, 500}, {1, 0, 0});
  for (int t = 0; t < 10; ++t) u.step({-1, 0, 0});
  EXPECT_NEAR(u.heading().x(), -1.0, 1e-9);
}

TEST(Movement, DesiredSpeedFollowsOnePlusCosineOverTwo) {
  OneUnit u("FVulture", {5000, 5000, 500}, {1, 0, 0});
  u.s.speed[0] = 64;
  // Pointing exactly away: desired speed 0, so the unit slows at its acceleration.
  u.step({-1, 0, 0});
  EXPECT_NEAR(u.s.speed[0], 64 - 6.4, 1e-9);
  // Perpendicular: theta is measured from the heading before this tick's turn.
  OneUnit v("FVulture", {5000, 5000, 500}, {1, 0, 0});
  v.s.speed[0] = 40;
  v.step({0, 1, 0});  // desired 64 (1 + cos 90) / 2 = 32: slows by at most 6.4
  EXPECT_NEAR(v.s.speed[0], 33.6, 1e-9);
}

TEST(Movement, ClimbRateBoundsVerticalSpeed) {
  OneUnit u("FVulture", {5000, 5000, 100}, {0, 0, 1});
  u.s.speed[0] = 64;
  for (int t = 0; t < 30; ++t) {
    const double z = u.position().z();
    u.step({0, 0, 1});
    EXPECT_LE(u.position().z() - z, 2.0 + 1e-9);  // 2 per tick, 20 per second
    EXPECT_LE(std::abs(u.velocity().z()), 20.0 + 1e-9);
  }
  EXPECT_NEAR(u.position().z(), 100 + 30 * 2.0, 1e-6);
}

TEST(Movement, AltitudeIsClampedToTheWorld) {
  OneUnit low("FVulture", {5000, 5000, 3}, {0, 0, -1});
  for (int t = 0; t < 20; ++t) {
    low.step({0, 0, -1});
    EXPECT_GE(low.position().z(), 0.0);
  }
  EXPECT_EQ(low.position().z(), 0.0);
  EXPECT_EQ(low.velocity().z(), 0.0);
  OneUnit high("FVulture", {5000, 5000, 998}, {0, 0, 1});
  for (int t = 0; t < 20; ++t) high.step({0, 0, 1});
  EXPECT_EQ(high.position().z(), 1000.0);
}

TEST(Movement, HorizontalPositionIsClampedToTheWorld) {
  OneUnit u("FVulture", {9990, 5000, 500}, {1, 0, 0});
  u.s.speed[0] = 64;
  for (int t = 0; t < 5; ++t) u.step({1, 0, 0});
  EXPECT_EQ(u.position().x(), 10000.0);
  EXPECT_EQ(u.velocity().x(), 0.0);
}

TEST(Movement, ZeroFieldKeepsHeadingAndStops) {
  OneUnit u("FVulture", {5000, 5000, 500}, Eigen::Vector3d(1, 1, 0));
  u.s.speed[0] = 30;
  const Eigen::Vector3d h = u.heading();
  for (int t = 0; t < 10; ++t) u.step({0, 0, 0});
  EXPECT_EQ(u.heading(), h);
  EXPECT_EQ(u.s.speed[0], 0.0);
}

// The four-lane version used by skirmishes must give the scalar's bits,
// including dead units, exact reversals and vertical headings.
TEST(Movement, LaneVersionMatchesTheScalarBitForBit) {
  const SimConfig& c = test::paper_config();
  Rng rng(44);
  const int n = 23;  // not a multiple of four: the tail goes the scalar way
  std::vector<MotionLimits> limits(n);
  SkirmishState s;
  s.unit_count = n;
  for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
    v->assign(n, 0.0);
  s.alive.assign(n, 1);
  std::vector<double> fx(n), fy(n), fz(n);
  for (int i = 0; i < n; ++i) {
    const UnitType& t = c.units[i % 2];
    const double turn = t.turn_rate * c.world.dt;
    limits[i] = {t.max_speed, t.acceleration * c.world.dt, std::cos(turn), std::sin(turn),
                 t.climb_rate};
    Eigen::Vector3d h(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (i == 5) h = Eigen::Vector3d(0, 0, 1);  // vertical, then asked to reverse
    h.normalize();
    s.hx[i] = h.x(), s.hy[i] = h.y(), s.hz[i] = h.z();
    s.px[i] = rng.uniform(0, 10000), s.py[i] = rng.uniform(0, 10000),
    s.pz[i] = rng.uniform(0, 1000);
    if (i == 7) s.px[i] = 9999.5;  // about to hit a wall
    s.speed[i] = rng.uniform(0, t.max_speed);
    fx[i] = rng.uniform(-5, 5), fy[i] = rng.uniform(-5, 5), fz[i] = rng.uniform(-5, 5);
    if (i % 6 == 1) fx[i] = -3 * h.x(), fy[i] = -3 * h.y(), fz[i] = -3 * h.z();  // exactly reversed
    if (i % 6 == 2) fx[i] = fy[i] = fz[i] = 0;                                   // no field
    if (i % 6 == 3) fx[i] = 2 * h.x(), fy[i] = 2 * h.y(), fz[i] = 2 * h.z();     // aligned
    if (i % 5 == 4) s.alive[i] = 0;
  }
  s.hx[5] = 0, s.hy[5] = 0, s.hz[5] = 1, fx[5] = 0, fy[5] = 0, fz[5] = -1;
  SkirmishState scalar = s, lanes = s;
  MotionTable table;
  table.assign(limits);
  for (int tick = 0; tick < 30; ++tick) {
    for (int i = 0; i < n; ++i) {
      if (!scalar.alive[i]) {
        scalar.vx[i] = scalar.vy[i] = scalar.vz[i] = scalar.speed[i] = 0;
        continue;
      }
      steer_and_move(scalar, i, limits[i], fx[i], fy[i], fz[i], c.world);
    }
    steer_and_move_all(lanes, table, fx, fy, fz, c.world);
    for (auto member :
         {&SkirmishState::px, &SkirmishState::py, &SkirmishState::pz, &SkirmishState::vx,
          &SkirmishState::vy, &SkirmishState::vz, &SkirmishState::hx, &SkirmishState::hy,
          &SkirmishState::hz, &SkirmishState::speed}) {
      for (int i = 0; i < n; ++i)
        ASSERT_EQ((lanes.*member)[i], (scalar.*member)[i]) << "unit " << i << " tick " << tick;
    }
  }
}

}  // namespace
}  // namespace micro3d
