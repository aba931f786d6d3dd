// The mechanics that are choices in configs/ (docs/MODEL.md): each of the
// authors' engine's laws (FastEcslent) against the paper's reading, on a
// constructed case where the two must differ.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/influence_map.hpp"
#include "sim/movement.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using test::place;

// One unit of a paper type, steered directly by a chosen field.
struct Mover {
  SkirmishState s;
  MotionLimits limits;
  WorldSpec world;

  Mover(const char* type_name, const MotionRules& rules, Eigen::Vector3d heading) {
    const SimConfig& c = test::paper_config();
    world = c.world;
    world.motion = rules;
    const UnitType& t = c.units[find_unit_type(c.units, type_name)];
    const double turn = t.turn_rate * world.dt;
    limits = {t.max_speed, t.acceleration * world.dt, std::cos(turn), std::sin(turn), t.climb_rate,
              turn};
    s.unit_count = 1;
    for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
      v->assign(1, 0.0);
    s.alive.assign(1, 1);
    s.alive_count = {1, 0};
    heading.normalize();
    s.px[0] = 5000, s.py[0] = 5000, s.pz[0] = 500;
    s.hx[0] = heading.x(), s.hy[0] = heading.y(), s.hz[0] = heading.z();
  }
  void step(Eigen::Vector3d f) { steer_and_move(s, 0, limits, f.x(), f.y(), f.z(), world); }
  Eigen::Vector3d heading() const { return {s.hx[0], s.hy[0], s.hz[0]}; }
};

MotionRules paper_rules() {
  return {};
}

MotionRules top_speed(double regain) {
  MotionRules r;
  r.speed_law = MotionRules::SpeedLaw::kTopSpeed;
  r.speed_regain = regain;
  return r;
}

TEST(SpeedLaw, TopSpeedIgnoresTheAngleToTheField) {
  // A field at 120 degrees to the heading: the paper's rule asks for a
  // quarter of top speed, FastEcslent's for all of it.
  const Eigen::Vector3d f(-0.5, std::sqrt(3.0) / 2, 0);
  Mover paper("FVulture", paper_rules(), {1, 0, 0}), fe("FVulture", top_speed(3), {1, 0, 0});
  paper.s.speed[0] = fe.s.speed[0] = 64;
  paper.limits.cos_turn = fe.limits.cos_turn = 1, paper.limits.sin_turn = fe.limits.sin_turn = 0;
  for (int t = 0; t < 20; ++t) paper.step(f), fe.step(f);  // no turning: the angle stays
  EXPECT_NEAR(paper.s.speed[0], 64 * 0.25, 1e-9);
  EXPECT_EQ(fe.s.speed[0], 64.0);
}

TEST(SpeedLaw, RegainAfterAStopIsGeometric) {
  // From a stop (a shot), FastEcslent's x3 per tick regains top speed in two
  // ticks; plain acceleration (regain 1) at 64 units/s^2 takes ten.
  for (const auto& [regain, ticks] : {std::pair{3.0, 2}, std::pair{1.0, 10}}) {
    Mover u("FVulture", top_speed(regain), {1, 0, 0});
    int reached = -1;
    for (int t = 1; t <= 20 && reached < 0; ++t) {
      u.step({1, 0, 0});
      EXPECT_LE(u.s.speed[0], 64.0);
      if (u.s.speed[0] >= 64.0 - 1e-9) reached = t;
    }
    EXPECT_EQ(reached, ticks) << "regain " << regain;
  }
}

TEST(TurnLaw, SlerpTakesAFractionOfTheRemainingAngle) {
  MotionRules r;
  r.turn_law = MotionRules::TurnLaw::kSlerp;
  Mover u("FVulture", r, {1, 0, 0});
  u.limits.turn_fraction = 0.25;
  double remaining = std::numbers::pi / 2;  // the field points along +y
  for (int t = 0; t < 5; ++t) {
    u.step({0, 1, 0});
    remaining *= 0.75;
    EXPECT_NEAR(std::acos(u.heading().y()), remaining, 1e-9) << t;
    EXPECT_NEAR(u.heading().z(), 0.0, 1e-12);
  }
  // The rate law turns a fixed angle per tick instead.
  Mover rate("FVulture", paper_rules(), {1, 0, 0});
  rate.step({0, 1, 0});
  EXPECT_NEAR(std::atan2(rate.heading().y(), rate.heading().x()), std::numbers::pi * 0.1, 1e-9);
}

TEST(VerticalLaw, AltitudeTargetClimbsAtTheClimbRateOnAHorizontalHeading) {
  MotionRules r;
  r.vertical_law = MotionRules::VerticalLaw::kAltitudeTarget;
  r.altitude_gain = 10;
  Mover u("FVulture", r, {1, 0, 1});
  u.limits.climb_rate = 2;  // FastEcslent's 2 units per second
  u.s.speed[0] = 64;
  for (int t = 0; t < 50; ++t) {
    const double z = u.s.pz[0];
    u.step({1, 0, 5});  // mostly up: the heading stays level, the climb is bounded
    EXPECT_EQ(u.heading().z(), 0.0);
    EXPECT_NEAR(u.s.pz[0] - z, 0.2, 1e-9);
  }
  // The target is z + gain * living * F_z: a small field stops the climb there.
  const double z = u.s.pz[0];
  u.step({1, 0, 0.001});
  EXPECT_NEAR(u.s.pz[0], z + 0.01, 1e-9);
  // The paper's heading law climbs along the 3D heading, far faster.
  Mover h("FVulture", paper_rules(), {1, 0, 1});
  h.limits.climb_rate = 20;  // its climb rate before issue 16: 2 units per tick
  h.s.speed[0] = 64;
  h.step({1, 0, 5});
  EXPECT_GT(h.s.pz[0] - 500, 1.0);
}

// A standing vulture between two dummies: A at 100 (in range), B at 150.
struct Standoff {
  SkirmishModel model = test::paper_model(test::zero_controller(), test::zero_controller());
  std::vector<UnitPlacement> units;
  Standoff(WeaponRules::Targeting targeting) {
    model.world.weapons.targeting = targeting;
    model.world.weapons.cooldown_clock = WeaponRules::CooldownClock::kAlways;
    model.world.weapons.stop_to_fire = false;
    model.types.push_back(test::dummy_type(40));  // two vulture shots
    const int dummy = static_cast<int>(model.types.size()) - 1;
    const int vulture = find_unit_type(model.types, "FVulture");
    units = {place(kPlayer, vulture, 5000, 5000, 500), place(kOpponent, dummy, 5100, 5000, 500),
             place(kOpponent, dummy, 4850, 5000, 500)};
  }
  SkirmishState run(int ticks) {
    model.world.tick_limit = ticks;
    Skirmish s(model, units);
    while (!s.finished()) s.step();
    return s.state();
  }
};

TEST(Targeting, ClosestEverKeepsFiringAtTheDeadRecordHolder) {
  const SkirmishState nearest = Standoff(WeaponRules::Targeting::kNearest).run(100);
  EXPECT_EQ(nearest.alive_count[kOpponent], 0);  // A, then B
  const SkirmishState record = Standoff(WeaponRules::Targeting::kClosestEver).run(100);
  EXPECT_EQ(record.alive[1], 0);
  EXPECT_EQ(record.alive[2], 1);  // B (150) is never closer than A's record (100)
  EXPECT_EQ(record.hp[2], 40.0);
  EXPECT_EQ(record.record_target[0], 1);
  EXPECT_DOUBLE_EQ(record.record_d2[0], 100.0 * 100.0);
}

TEST(Targeting, ClosestEverMovesToALivingEnemyThatComesCloser) {
  Standoff st(WeaponRules::Targeting::kClosestEver);
  st.units[2].position.x() = 5000 - 99;  // B closer than A from the start: B is the record
  const SkirmishState s = st.run(100);
  EXPECT_EQ(s.alive[2], 0);
  EXPECT_EQ(s.alive[1], 1);  // A (100) is never closer than B's 99
}

TEST(InfluenceOwnership, OwnMapTargetsTheOtherSidesMapWithItsParameters) {
  // The player's own parameters would put its target on the enemy (falloff
  // 0: the cube is flat, ties go to the cell nearest the player); the
  // opponent's put it 3 cells out (falloff 1, radius 3: the ring is lowest).
  ControllerParams player = test::zero_controller(TargetRule::kInfluenceMap);
  player.im = {1, 0.0, 0.0, 0.0, 1.0};
  ControllerParams opponent = test::zero_controller();
  opponent.im = {3, 1.0, 0.0, 0.0, 1.0};
  SkirmishModel model = test::paper_model(player, opponent);
  model.types.push_back(test::dummy_type(1e9));
  const int dummy = static_cast<int>(model.types.size()) - 1;
  const std::vector<UnitPlacement> units{place(kPlayer, dummy, 3050, 5050, 550),
                                         place(kOpponent, dummy, 5050, 5050, 550)};
  auto target = [&](InfluenceOwnership own) {
    model.world.im_ownership = own;
    Skirmish s(model, units);
    s.step();
    return s.state().im_target[kPlayer];
  };
  EXPECT_TRUE(target(InfluenceOwnership::kEnemyMap).isApprox(Eigen::Vector3d(4950, 5050, 550)));
  EXPECT_TRUE(target(InfluenceOwnership::kOwnMap).isApprox(Eigen::Vector3d(4750, 5050, 550)));
}

TEST(CloudCentring, GroundCentresTheShellBelowTheGroup) {
  ScenarioSpec sc;
  GroupSpec vultures{kPlayer, 0, 3, Shape::kClump, {5000, 5000, 500}, 100};
  GroupSpec zealots{kOpponent, 1, 200, Shape::kCloud, {5000, 5000, 500}, 400, 10};
  zealots.centre_on_ground = true;
  sc.groups = {vultures, zealots};
  const std::vector<UnitPlacement> units = place_units(sc, 7);
  int below_ground = 0;
  for (const auto& u : units) {
    if (u.side != kOpponent) continue;
    const double r = (u.position - Eigen::Vector3d(5000, 5000, 0)).norm();
    EXPECT_GE(r, 390 - 1e-9);
    EXPECT_LE(r, 410 + 1e-9);
    below_ground += u.position.z() < 0;
  }
  // Half the shell lies below altitude 0 (movement clamps those units to it).
  EXPECT_GT(below_ground, 60);
  EXPECT_LT(below_ground, 140);
}

MotionRules altitude_target(MotionRules::AltitudeClamp clamp, double aim_floor) {
  MotionRules r;
  r.vertical_law = MotionRules::VerticalLaw::kAltitudeTarget;
  r.altitude_gain = 10;
  r.altitude_clamp = clamp;
  r.altitude_aim_floor = aim_floor;
  return r;
}

TEST(AltitudeClamp, NoneLeavesAUnitBelowGroundToClimbBack) {
  // A unit 100 below the floor (FastEcslent's Spread puts half a cloud
  // there): the box lifts it at once; without the clamp it climbs back at
  // the climb rate toward an aim of at least the floor.
  for (const auto clamp : {MotionRules::AltitudeClamp::kBox, MotionRules::AltitudeClamp::kNone}) {
    Mover u("FVulture", altitude_target(clamp, 2), {1, 0, 0});
    u.limits.climb_rate = 2;
    u.s.pz[0] = -100;
    u.step({1, 0, -1});  // the field points down: the aim is the floor, 2
    if (clamp == MotionRules::AltitudeClamp::kBox) {
      EXPECT_EQ(u.s.pz[0], 0.0);
    } else {
      EXPECT_NEAR(u.s.pz[0], -99.8, 1e-9);
    }
  }
  // The ceiling is not enforced either: above it, the aim (at most the
  // ceiling) brings the unit down at the climb rate.
  Mover high("FVulture", altitude_target(MotionRules::AltitudeClamp::kNone, 2), {1, 0, 0});
  high.limits.climb_rate = 2;
  high.s.pz[0] = 1100;
  high.step({1, 0, 1});
  EXPECT_NEAR(high.s.pz[0], 1099.8, 1e-9);
}

TEST(AltitudeClamp, TheAimFloorKeepsTheAimTwoAboveGround) {
  // At altitude 1 with a field pointing down: an aim floor of 0 descends,
  // FastEcslent's 2 climbs.
  auto after = [](double floor) {
    Mover u("FVulture", altitude_target(MotionRules::AltitudeClamp::kBox, floor), {1, 0, 0});
    u.limits.climb_rate = 2;
    u.s.pz[0] = 1;
    u.step({1, 0, -1});
    return u.s.pz[0];
  };
  EXPECT_NEAR(after(0), 0.8, 1e-9);
  EXPECT_NEAR(after(2), 1.2, 1e-9);
}

// A player unit 100 from its influence-map target (the cell of a dummy
// enemy), heading +y with the target pulling it toward +x.
struct NearTarget {
  SkirmishModel model;
  std::vector<UnitPlacement> units;
  NearTarget() {
    ControllerParams player = test::zero_controller(TargetRule::kInfluenceMap);
    player.fields[kTarget] = {1000, 0};
    player.im = {0, 0.0, 0.0, 0.0, 1.0};
    model = test::paper_model(player, test::zero_controller());
    model.types.push_back(test::dummy_type(1e9));
    const int dummy = static_cast<int>(model.types.size()) - 1;
    const int vulture = find_unit_type(model.types, "FVulture");
    units = {place(kPlayer, vulture, 4950, 5050, 550), place(kOpponent, dummy, 5050, 5050, 550)};
    units[0].heading = Eigen::Vector3d::UnitY();
  }
  SkirmishState run(int ticks) {
    model.world.tick_limit = ticks;
    Skirmish s(model, units);
    while (!s.finished()) s.step();
    return s.state();
  }
};

TEST(Arrival, CoastHoldsTheHeadingWithinTheRadiusOfTheTarget) {
  NearTarget none;
  const SkirmishState turned = none.run(1);
  EXPECT_GT(turned.hx[0], 0.1);  // turning toward the target
  NearTarget coast;
  coast.model.world.motion.arrival = MotionRules::Arrival::kCoast;
  coast.model.world.motion.arrival_radius = 141.42135623730951;
  const SkirmishState held = coast.run(1);
  EXPECT_EQ(held.hx[0], 0.0);
  EXPECT_EQ(held.hy[0], 1.0);
  EXPECT_GT(held.py[0], 5050.0);  // and moving on along it
  // Beyond the radius the field steers again.
  coast.model.world.motion.arrival_radius = 99;
  EXPECT_GT(coast.run(1).hx[0], 0.1);
}

TEST(FirstRebuild, AfterIntervalTargetsTheInitialPointUntilTheFirstRebuild) {
  NearTarget start;
  start.model.world.im_rebuild_interval = 20;
  const SkirmishState at_start = start.run(1);
  EXPECT_GE(at_start.im_target_cell[kPlayer], 0);
  EXPECT_TRUE(at_start.im_target[kPlayer].isApprox(Eigen::Vector3d(5050, 5050, 550)));
  EXPECT_GT(at_start.hx[0], 0.1);  // toward +x, the enemy's cell
  NearTarget later;
  later.model.world.im_rebuild_interval = 20;
  later.model.world.im_first_rebuild = FirstRebuild::kAfterInterval;
  later.model.world.im_initial_target = {39.0625, 39.0625, 39.0625};
  const SkirmishState before = later.run(1);
  EXPECT_EQ(before.im_target_cell[kPlayer], -1);
  EXPECT_EQ(before.im_target[kPlayer], Eigen::Vector3d(39.0625, 39.0625, 39.0625));
  EXPECT_LT(before.hx[0], -0.1);  // toward the far corner
  const SkirmishState after = later.run(21);
  EXPECT_TRUE(after.im_target[kPlayer].isApprox(Eigen::Vector3d(5050, 5050, 550)));
}

}  // namespace
}  // namespace micro3d
