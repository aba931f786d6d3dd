// Steering limits: top speed, acceleration, turn rate, climb rate and the
// world's bounds, on one unit driven by a chosen desired direction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
    const UnitType& t = c.units[find_unit_type(c.units, type_name)];
    const double turn = t.turn_rate * world.dt;
    limits = {t.max_speed, t.acceleration * world.dt, std::cos(turn), std::sin(turn), t.climb_rate};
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

}  // namespace
}  // namespace micro3d
