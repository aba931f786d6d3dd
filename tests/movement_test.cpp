// Steering limits: top speed, acceleration, turn rate, climb rate and the
// world's bounds, on one unit driven by a chosen desired direction.
#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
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
  void step(Eigen::Vector3d f, double desired_speed = kLawSpeed) {
    steer_and_move(s, 0, limits, f.x(), f.y(), f.z(), world, desired_speed);
  }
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

// A given desired speed (a steering override's) replaces the law's: 0 stops
// the unit at its acceleration while it still turns, half the top speed is
// reached and held, and values past either end are clamped.
TEST(Movement, AGivenDesiredSpeedReplacesTheLaws) {
  OneUnit u("FVulture", {5000, 5000, 500}, {1, 0, 0});
  u.s.speed[0] = 64;
  for (int t = 1; t <= 9; ++t) {
    u.step({1, 0, 0}, 0.0);  // the law alone would keep 64 along the heading
    EXPECT_NEAR(u.s.speed[0], 64 - 6.4 * t, 1e-9);
  }
  u.step({1, 0, 0}, 0.0), u.step({1, 0, 0}, 0.0);
  EXPECT_EQ(u.s.speed[0], 0.0);
  const Eigen::Vector3d p = u.position();
  u.step({0, 1, 0}, 0.0);
  EXPECT_GT(u.heading().y(), 0.1);  // turning on the spot
  EXPECT_EQ(u.position(), p);
  for (int t = 0; t < 20; ++t) u.step({0, 1, 0}, 32.0);
  EXPECT_NEAR(u.s.speed[0], 32.0, 1e-12);
  for (int t = 0; t < 20; ++t) u.step({0, 1, 0}, 1e9);
  EXPECT_EQ(u.s.speed[0], 64.0);
  for (int t = 0; t < 20; ++t) u.step({0, 1, 0}, -5.0);
  EXPECT_EQ(u.s.speed[0], 0.0);
  // A zero direction with a speed keeps the heading and goes at that speed.
  const Eigen::Vector3d h = u.heading();
  for (int t = 0; t < 20; ++t) u.step({0, 0, 0}, 16.0);
  EXPECT_EQ(u.heading(), h);
  EXPECT_NEAR(u.s.speed[0], 16.0, 1e-12);
}

// Under FastEcslent's top-speed law a given speed is the top: the cap the
// speed drops to at once (the law brakes by its cap alone) and the aim it
// regains toward; the top speed itself is the law's own, bit for bit.
TEST(Movement, AGivenDesiredSpeedIsTheTopUnderTheTopSpeedLaw) {
  OneUnit u("FVulture", {5000, 5000, 500}, {1, 0, 0});
  u.world.motion.speed_law = MotionRules::SpeedLaw::kTopSpeed;
  u.world.motion.speed_regain = 3;
  u.s.speed[0] = 64;
  u.step({1, 0, 0}, 32.0);
  EXPECT_EQ(u.s.speed[0], 32.0);
  u.step({1, 0, 0}, 32.0);
  EXPECT_EQ(u.s.speed[0], 32.0);
  u.step({1, 0, 0}, 0.0);
  EXPECT_EQ(u.s.speed[0], 0.0);
  u.step({1, 0, 0}, 32.0);  // 3 x 6.4, then 3 x (19.2 - 6.4) capped at 32
  EXPECT_NEAR(u.s.speed[0], 19.2, 1e-12);
  u.step({1, 0, 0}, 32.0);
  EXPECT_EQ(u.s.speed[0], 32.0);
  OneUnit a = u, b = u;
  for (int t = 0; t < 5; ++t) a.step({1, 1, 0}), b.step({1, 1, 0}, 64.0);
  EXPECT_EQ(a.s.speed[0], 64.0);
  EXPECT_EQ(a.position(), b.position());
  EXPECT_EQ(a.s.speed[0], b.s.speed[0]);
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

// What steer_general decides for one unit's heading under altitude-target
// and the rate law, by its own arithmetic, so that the lane test below can
// show every way was taken, the rare one among them: a field just past
// cos_turn whose acos still does not exceed the rate angle (so the unit
// snaps to it although cos_theta < cos_turn).
enum class Turn { kNoField, kAligned, kSnapPastCosTurn, kRotate, kHold, kCount };

Turn altitude_turn(double hx, double hy, double hz, double fx, double fy, double fz,
                   const MotionLimits& lim) {
  if (hz != 0) {
    const double n = std::sqrt(hx * hx + hy * hy);
    hx = n > 0 ? hx / n : 1.0, hy = n > 0 ? hy / n : 0.0, hz = 0;
  }
  const double fn2 = fx * fx + fy * fy + fz * fz;
  if (!(fn2 > 0 && std::isfinite(fn2))) return Turn::kNoField;
  const double uz0 = 0.0;
  const double un2 = fx * fx + fy * fy + uz0 * uz0;
  if (!(un2 > 0)) return Turn::kNoField;
  const double uinv = 1.0 / std::sqrt(un2);
  const double cos_theta =
      std::clamp(hx * (fx * uinv) + hy * (fy * uinv) + hz * (uz0 * uinv), -1.0, 1.0);
  if (cos_theta >= lim.cos_turn) return Turn::kAligned;
  const double angle = std::atan2(lim.sin_turn, lim.cos_turn);
  if (angle >= std::acos(cos_theta)) return Turn::kSnapPastCosTurn;
  return angle > 0 ? Turn::kRotate : Turn::kHold;
}

// Bits, so that NaN positions (a NaN field's altitude) compare too.
std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// The lane version of the altitude-target law (configs/, the default: desired
// speed, rate turn, altitude_clamp none; and the box clamp) gives
// steer_general's bits on every unit, over many random states and fields
// and the edge cases: zero, non-finite, tiny and huge fields, fields exactly
// reversed, straight up or down, aligned, and at the rate angle to within a
// few ulps; tilted and vertical headings at the start (flattened), units
// below the aim's floor and below ground, dead units, no one living (a lift
// of 0).
// The same for FastEcslent's speed and turn laws, alone and together (its
// profiles' combination), and for the 3D heading with them (every
// combination but the paper's own, which steer_paper_lanes has), all of
// which run on the same lanes.
struct GeneralLaws {
  MotionRules::TurnLaw turn;
  MotionRules::SpeedLaw speed;
  MotionRules::VerticalLaw vertical = MotionRules::VerticalLaw::kAltitudeTarget;
};
class GeneralLanes : public testing::TestWithParam<GeneralLaws> {};

TEST_P(GeneralLanes, LaneVersionMatchesTheScalarBitForBit) {
  const SimConfig& c = test::default_config();
  ASSERT_EQ(c.world.motion.vertical_law, MotionRules::VerticalLaw::kAltitudeTarget);
  const GeneralLaws laws = GetParam();
  const bool planar = laws.vertical == MotionRules::VerticalLaw::kAltitudeTarget;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Rng rng(2027);
  const int n = 23;  // two groups of eight, one of four, three units the scalar way
  constexpr int kRounds = 400, kTicks = 12;
  std::array<long, static_cast<int>(Turn::kCount)> turns{};
  long compared = 0;
  for (int round = 0; round < kRounds; ++round) {
    WorldSpec world = c.world;
    world.motion.altitude_clamp =
        round % 2 ? MotionRules::AltitudeClamp::kBox : MotionRules::AltitudeClamp::kNone;
    world.motion.turn_law = laws.turn, world.motion.speed_law = laws.speed;
    world.motion.vertical_law = laws.vertical;
    // The paper's own combination has lanes of its own (steer_paper_lanes).
    if (world.motion.is_paper_default())
      world.motion.altitude_clamp = MotionRules::AltitudeClamp::kNone;
    world.motion.speed_regain = 3;  // FastEcslent's (configs/fastecslent/)
    std::vector<MotionLimits> limits(n);
    SkirmishState s;
    s.unit_count = n;
    for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
      v->assign(n, 0.0);
    s.alive.assign(n, 1);
    for (int i = 0; i < n; ++i) {
      const UnitType& t = c.units[i % 2];
      // The profile's turn rates, none, and any up to 4 radians a tick
      // (past pi the rate angle wraps), some climb rates beside the profile's.
      const int kind = static_cast<int>(rng.below(4));
      const double turn = kind == 0   ? rng.uniform(0, 4)
                          : kind == 1 ? (rng.below(4) == 0 ? 0.0 : rng.uniform(0, 0.5))
                                      : t.turn_rate * world.dt;
      limits[i] = {t.max_speed,
                   t.acceleration * world.dt,
                   std::cos(turn),
                   std::sin(turn),
                   rng.below(3) == 0 ? rng.uniform(0, 30) : t.climb_rate,
                   turn};
      Eigen::Vector3d h(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      const int start = static_cast<int>(rng.below(8));
      if (start == 0) h = {0, 0, rng.below(2) ? 1.0 : -1.0};  // vertical: flattened to +x
      if (start == 1) h.z() = 0;                              // level already
      h.normalize();
      if (start == 2) h.z() = -0.0;  // level with a negative zero, kept as it is
      s.hx[i] = h.x(), s.hy[i] = h.y(), s.hz[i] = h.z();
      s.px[i] = rng.uniform(-16100, 26100), s.py[i] = rng.uniform(-16000, 26000);
      if (rng.below(6) == 0) s.px[i] = world.max.x() - rng.uniform(0, 3);  // at a wall
      // Below ground, below the aim's floor of 2, in the air, above the box.
      const double z_kinds[] = {rng.uniform(-100, 0), rng.uniform(0, 2), rng.uniform(2, 1000),
                                rng.uniform(1000, 1100)};
      s.pz[i] = z_kinds[rng.below(4)];
      s.speed[i] = rng.uniform(0, t.max_speed);
      if (rng.below(5) == 0) s.alive[i] = 0;
    }
    SkirmishState scalar = s, lanes = s;
    MotionTable table;
    table.assign(limits);
    std::vector<double> fx(n), fy(n), fz(n);
    for (int tick = 0; tick < kTicks; ++tick) {
      // A NaN altitude (a NaN field's, or 0 x inf with no one living) only
      // on a round's last tick: one NaN source per result, so its bits do
      // not depend on which operand of a commutative operation comes first.
      const bool last = tick == kTicks - 1;
      const int living = rng.below(8) == 0 ? 0 : 1 + static_cast<int>(rng.below(33));
      const int side0 = living == 0 ? 0 : static_cast<int>(rng.below(living + 1));
      scalar.alive_count = lanes.alive_count = {side0, living - side0};
      for (int i = 0; i < n; ++i) {
        // The current heading, level as the law makes it.
        double hx = scalar.hx[i], hy = scalar.hy[i];
        if (scalar.hz[i] != 0) {
          const double hn = std::sqrt(hx * hx + hy * hy);
          hx = hn > 0 ? hx / hn : 1.0, hy = hn > 0 ? hy / hn : 0.0;
        }
        const double scale = rng.uniform(0.01, 100);
        const double up = rng.uniform(-5, 5);
        fx[i] = rng.uniform(-5, 5), fy[i] = rng.uniform(-5, 5), fz[i] = up;
        switch (rng.below(12)) {
          case 0:  // no field
            fx[i] = fy[i] = fz[i] = 0;
            break;
          case 1:  // exactly reversed, level or with a vertical part
            fx[i] = -scale * hx, fy[i] = -scale * hy, fz[i] = rng.below(2) ? 0.0 : up;
            break;
          case 2:  // exactly reversed in 3D, from the heading as it was
            fx[i] = -scale * scalar.hx[i], fy[i] = -scale * scalar.hy[i],
            fz[i] = -scale * scalar.hz[i];
            break;
          case 3:  // straight up or down
            fx[i] = fy[i] = 0;
            break;
          case 4:  // aligned
            fx[i] = scale * hx, fy[i] = scale * hy;
            break;
          case 5:
          case 6: {  // at the rate angle to the heading, to within a few ulps
            const double a = std::atan2(limits[i].sin_turn, limits[i].cos_turn);
            const double off = (rng.below(2) ? 1 : -1) * (a + (static_cast<int>(rng.below(9)) - 4) *
                                                                  0x1p-52 * std::max(a, 1e-3));
            const double phi = std::atan2(hy, hx) + off;
            fx[i] = scale * std::cos(phi), fy[i] = scale * std::sin(phi);
            if (rng.below(2)) fz[i] = 0;
            break;
          }
          case 7: {  // non-finite across, a finite or infinite altitude part
            const double v[] = {inf, -inf, nan};
            (rng.below(2) ? fx[i] : fy[i]) = v[rng.below(3)];
            if (rng.below(2)) fz[i] = rng.below(2) ? inf : -inf;
            if (living == 0 && !last) fz[i] = up;  // 0 x inf is NaN
            break;
          }
          case 8:  // a NaN or infinite altitude part only
            fz[i] = last ? (rng.below(2) ? nan : inf) : (living > 0 ? -inf : up);
            break;
          case 9:  // tiny: squares underflow (some to zero: no heading to follow)
            fx[i] *= 1e-161, fy[i] *= rng.below(2) ? 1e-161 : 1e-170,
                fz[i] *= rng.below(2) ? 1e-150 : 1e-170;
            break;
          case 10:  // huge: the squares overflow (no field) or nearly
            fx[i] *= rng.below(2) ? 1e200 : 1e150, fy[i] *= 1e150, fz[i] *= 1e150;
            break;
          default:  // any field
            break;
        }
        if (scalar.alive[i])
          ++turns[static_cast<int>(altitude_turn(scalar.hx[i], scalar.hy[i], scalar.hz[i], fx[i],
                                                 fy[i], fz[i], limits[i]))];
      }
      for (int i = 0; i < n; ++i) {
        if (!scalar.alive[i]) {
          scalar.vx[i] = scalar.vy[i] = scalar.vz[i] = scalar.speed[i] = 0;
          continue;
        }
        steer_and_move(scalar, i, limits[i], fx[i], fy[i], fz[i], world);
      }
      steer_and_move_all(lanes, table, fx, fy, fz, world);
      for (auto member :
           {&SkirmishState::px, &SkirmishState::py, &SkirmishState::pz, &SkirmishState::vx,
            &SkirmishState::vy, &SkirmishState::vz, &SkirmishState::hx, &SkirmishState::hy,
            &SkirmishState::hz, &SkirmishState::speed}) {
        for (int i = 0; i < n; ++i) {
          ASSERT_EQ(bits((lanes.*member)[i]), bits((scalar.*member)[i]))
              << "unit " << i << " round " << round << " tick " << tick << ": "
              << (lanes.*member)[i] << " against " << (scalar.*member)[i];
          ++compared;
        }
      }
    }
  }
  // Every way through the rate law was taken, many times (the Slerp law
  // snaps at a turn share of 1 or more, and rotates otherwise).
  if (laws.turn == MotionRules::TurnLaw::kRate && planar) {
    for (int k = 0; k < static_cast<int>(Turn::kCount); ++k)
      EXPECT_GE(turns[k], 20) << "turn case " << k;
  }
  EXPECT_EQ(compared, 10L * n * kRounds * kTicks);
}

std::vector<GeneralLaws> every_general_combination() {
  std::vector<GeneralLaws> out;
  for (auto vertical :
       {MotionRules::VerticalLaw::kAltitudeTarget, MotionRules::VerticalLaw::kHeading})
    for (auto turn : {MotionRules::TurnLaw::kRate, MotionRules::TurnLaw::kSlerp})
      for (auto speed : {MotionRules::SpeedLaw::kDesiredSpeed, MotionRules::SpeedLaw::kTopSpeed})
        out.push_back({turn, speed, vertical});
  return out;
}

INSTANTIATE_TEST_SUITE_P(
    Laws, GeneralLanes, testing::ValuesIn(every_general_combination()),
    [](const testing::TestParamInfo<GeneralLaws>& info) {
      return std::string(info.param.vertical == MotionRules::VerticalLaw::kHeading ? "Heading"
                                                                                   : "Altitude") +
             (info.param.turn == MotionRules::TurnLaw::kSlerp ? "Slerp" : "Rate") +
             (info.param.speed == MotionRules::SpeedLaw::kTopSpeed ? "TopSpeed" : "DesiredSpeed");
    });

// Given desired speeds on every law with a lane version and the scalar one
// (the paper's words, the shipped default, FastEcslent's): the law's own
// speed given back (law_desired_speed, or NaN) changes no bit, and any
// given speeds give the lanes the scalar's bits.
// The lanes skip acos below MotionTable::acos_floor because the comparison
// is certainly false there; this samples that claim for many turn limits,
// densely just below the floor and at random down to -1, and checks that
// the window left above the floor is narrow.
TEST(Movement, BelowTheAcosFloorTheRateAngleIsNeverReached) {
  Rng rng(20261224);
  std::vector<MotionLimits> limits;
  for (double degrees : {0.001, 1.0, 5.5, 18.0, 45.0, 90.0, 135.0, 179.0, 179.999}) {
    const double turn = degrees * std::numbers::pi / 180;
    limits.push_back({64, 6.4, std::cos(turn), std::sin(turn), 2.0});
  }
  for (int k = 0; k < 40; ++k) {
    const double turn = rng.uniform(0, std::numbers::pi);
    limits.push_back({40, 4.0, std::cos(turn), std::sin(turn), 2.0});
  }
  MotionTable table;
  table.assign(limits);
  int certified = 0;
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const double floor = table.acos_floor[i], angle = table.rate_angle[i];
    if (floor == -std::numeric_limits<double>::infinity()) continue;
    ++certified;
    EXPECT_LT(floor, table.cos_turn[i]);
    EXPECT_GT(floor, table.cos_turn[i] - 2e-9) << "the window is about 1e-9 wide";
    double c = floor;
    for (int step = 0; step < 2000; ++step, c = std::nextafter(c, -2.0))
      ASSERT_FALSE(angle >= std::acos(c)) << i << " at " << c;
    for (int sample = 0; sample < 20000; ++sample) {
      const double r = rng.uniform(-1, floor);
      ASSERT_FALSE(angle >= std::acos(r)) << i << " at " << r;
    }
  }
  // Only a turn limit within the window of a half turn goes uncertified.
  EXPECT_GE(certified, static_cast<int>(limits.size()) - 1);
}

// The scalar laws (steer_general: here top speed, the rate turn and the
// altitude law, a combination without lanes) skip acos within the turn
// limit and below acos_floor, and rotate by the limit's precomputed cosine
// and sine. Their decision is still the definition's, which calls acos every
// time (altitude_turn above): a unit snaps to the field (its heading becomes
// the field's direction, bit for bit) exactly when the definition says so,
// and otherwise turns by the rate angle. Fields are sampled at the limit to
// within ulps, in the window above the floor, just below it and anywhere.
TEST(Movement, ScalarRateTurnDecidesAsTheDefinitionDoes) {
  const SimConfig& c = test::default_config();
  WorldSpec world = c.world;
  world.motion.speed_law = MotionRules::SpeedLaw::kTopSpeed;
  ASSERT_FALSE(world.motion.is_paper_default());
  ASSERT_EQ(world.motion.vertical_law, MotionRules::VerticalLaw::kAltitudeTarget);
  ASSERT_EQ(world.motion.turn_law, MotionRules::TurnLaw::kRate);
  Rng rng(20261225);
  std::array<long, static_cast<int>(Turn::kCount)> turns{};
  for (double degrees : {5.5, 18.0, 45.0, 90.0, 179.0}) {
    const double turn = degrees * std::numbers::pi / 180;
    const MotionLimits lim{64, 6.4, std::cos(turn), std::sin(turn), 2.0, turn};
    const RateTurn rate = rate_turn_of(lim);
    for (int k = 0; k < 4000; ++k) {
      const double start = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const int kind = static_cast<int>(rng.below(4));
      const double off = kind == 0   ? rng.uniform(-64, 64) * 1e-16
                         : kind == 1 ? rng.uniform(-3e-9, 3e-9)
                         : kind == 2
                             ? rng.uniform(-1e-6, 1e-6)
                             : rng.uniform(-std::numbers::pi, std::numbers::pi) - rate.angle;
      const double to = start + rate.angle + off;
      SkirmishState s;
      s.unit_count = 1;
      for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
        v->assign(1, 0.0);
      s.alive.assign(1, 1);
      s.px[0] = s.py[0] = 5000, s.pz[0] = 500, s.speed[0] = 30;
      s.hx[0] = std::cos(start), s.hy[0] = std::sin(start);
      const double fx = 100 * std::cos(to), fy = 100 * std::sin(to), fz = 3;
      const Turn expected = altitude_turn(s.hx[0], s.hy[0], 0, fx, fy, fz, lim);
      ++turns[static_cast<int>(expected)];
      const double before_x = s.hx[0], before_y = s.hy[0];
      steer_and_move(s, 0, lim, fx, fy, fz, world);
      const double uinv = 1.0 / std::sqrt(fx * fx + fy * fy);
      const bool snapped = bits(s.hx[0]) == bits(fx * uinv) && bits(s.hy[0]) == bits(fy * uinv);
      const bool snap = expected == Turn::kAligned || expected == Turn::kSnapPastCosTurn;
      if (snap) {
        ASSERT_TRUE(snapped) << degrees << " " << k;
      } else {
        ASSERT_EQ(expected, Turn::kRotate);
        const double turned =
            std::acos(std::clamp(s.hx[0] * before_x + s.hy[0] * before_y, -1., 1.));
        ASSERT_NEAR(turned, rate.angle, 1e-6) << degrees << " " << k;
      }
    }
  }
  // Every way was taken, the rare snap past cos_turn among them.
  EXPECT_GT(turns[static_cast<int>(Turn::kAligned)], 0);
  EXPECT_GT(turns[static_cast<int>(Turn::kSnapPastCosTurn)], 0);
  EXPECT_GT(turns[static_cast<int>(Turn::kRotate)], 0);
}

TEST(Movement, GivenDesiredSpeedsKeepTheBits) {
  static const SimConfig fastecslent = load_sim_config(MICRO3D_TEST_CONFIG_DIR "/fastecslent");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = 23;  // lane groups and a scalar tail
  long compared = 0, given_back = 0;
  for (const SimConfig* c : {&test::paper_config(), &test::default_config(), &fastecslent}) {
    Rng rng(77);
    for (int round = 0; round < 40; ++round) {
      std::vector<MotionLimits> limits(n);
      SkirmishState s;
      s.unit_count = n;
      for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
        v->assign(n, 0.0);
      s.alive.assign(n, 1);
      s.alive_count = {5, 18};
      for (int i = 0; i < n; ++i) {
        const UnitType& t = c->units[i % 2];
        const double turn = t.turn_rate * c->world.dt;
        limits[i] = {t.max_speed,    t.acceleration * c->world.dt,
                     std::cos(turn), std::sin(turn),
                     t.climb_rate,   turn};
        Eigen::Vector3d h(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        if (rng.below(4) == 0) h.z() = 0;
        h.normalize();
        s.hx[i] = h.x(), s.hy[i] = h.y(), s.hz[i] = h.z();
        s.px[i] = rng.uniform(0, 10000), s.py[i] = rng.uniform(0, 10000);
        s.pz[i] = rng.uniform(0, 1000);
        s.speed[i] = rng.uniform(0, t.max_speed);
        if (rng.below(6) == 0) s.alive[i] = 0;
      }
      MotionTable table;
      table.assign(limits);
      SkirmishState plain = s, law = s, lanes = s, scalar = s;
      std::vector<double> fx(n), fy(n), fz(n), own(n), any(n);
      for (int tick = 0; tick < 10; ++tick) {
        for (int i = 0; i < n; ++i) {
          fx[i] = rng.uniform(-5, 5), fy[i] = rng.uniform(-5, 5), fz[i] = rng.uniform(-5, 5);
          const int kind = static_cast<int>(rng.below(5));
          if (kind == 0) fx[i] = fy[i] = fz[i] = 0;  // no field
          if (kind == 1) fx[i] = 3 * law.hx[i], fy[i] = 3 * law.hy[i], fz[i] = 3 * law.hz[i];
          own[i] = rng.below(5) == 0 ? nan
                                     : law_desired_speed(law, i, limits[i].max_speed, fx[i], fy[i],
                                                         fz[i], c->world);
          any[i] = rng.below(4) == 0 ? nan : rng.uniform(-10, 80);  // some past either end
        }
        steer_and_move_all(plain, table, fx, fy, fz, c->world);
        steer_and_move_all(law, table, fx, fy, fz, c->world, own.data());
        steer_and_move_all(lanes, table, fx, fy, fz, c->world, any.data());
        for (int i = 0; i < n; ++i) {
          if (!scalar.alive[i]) {
            scalar.vx[i] = scalar.vy[i] = scalar.vz[i] = scalar.speed[i] = 0;
            continue;
          }
          steer_and_move(scalar, i, limits[i], fx[i], fy[i], fz[i], c->world, any[i]);
          given_back += own[i] == own[i];
        }
        for (auto member :
             {&SkirmishState::px, &SkirmishState::py, &SkirmishState::pz, &SkirmishState::vx,
              &SkirmishState::vy, &SkirmishState::vz, &SkirmishState::hx, &SkirmishState::hy,
              &SkirmishState::hz, &SkirmishState::speed}) {
          for (int i = 0; i < n; ++i) {
            ASSERT_EQ(bits((law.*member)[i]), bits((plain.*member)[i]))
                << c->dir << " unit " << i << " round " << round << " tick " << tick;
            ASSERT_EQ(bits((lanes.*member)[i]), bits((scalar.*member)[i]))
                << c->dir << " unit " << i << " round " << round << " tick " << tick;
            ++compared;
          }
        }
      }
      // The given speeds did steer: the runs with them parted from the law's.
      EXPECT_NE(lanes.speed, plain.speed);
    }
  }
  EXPECT_EQ(compared, 3L * 40 * 10 * 10 * n);
  EXPECT_GT(given_back, 3L * 40 * 10 * n / 2);
}

}  // namespace
}  // namespace micro3d
