#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "replays/behaviour.hpp"
#include "replays/behaviour_summary.hpp"

namespace micro3d::replay {
namespace {

constexpr double kDt = 0.1;
constexpr int kVulture = 0;  // range 256, speed 64, cooldown 1.1 s
constexpr int kZealot = 1;   // range 224, speed 40, cooldown 1.24 s
constexpr double kTol = 1e-9;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator*(Vec3 a, double k) {
  return {a.x * k, a.y * k, a.z * k};
}

struct UnitState {
  Vec3 p, v;
  bool alive = true;
};
using Motion = std::function<UnitState(int tick)>;

// Straight-line motion at a constant velocity (units per second).
Motion linear(Vec3 start, Vec3 velocity = {}) {
  return [=](int tick) { return UnitState{start + velocity * (tick * kDt), velocity}; };
}

// Moves like `motion` until `stop`, then rests where it got to.
Motion until(int stop, Motion motion) {
  return [=](int tick) {
    if (tick < stop) return motion(tick);
    return UnitState{motion(stop).p, {}};
  };
}

// Alive only in the frames before `death`; later frames keep the last state.
Motion dies_at(int death, Motion motion) {
  return [=](int tick) {
    if (tick < death) return motion(tick);
    UnitState s = motion(death - 1);
    s.alive = false;
    return s;
  };
}

// A replay in memory: vultures and zealots, each unit's motion given as a
// function of the tick, shots added by hand.
class ReplayBuilder {
 public:
  ReplayBuilder() {
    replay_.meta.dt = kDt;
    replay_.meta.types = {{"FVulture", 80, 64, 256, 1.1, 20}, {"FZealot", 160, 40, 224, 1.24, 32}};
  }

  int add(int type, int side, Motion motion) {
    replay_.meta.units.push_back({type, side});
    motions_.push_back(std::move(motion));
    return static_cast<int>(motions_.size()) - 1;
  }

  // `shooter` attacks `target` in ticks first, first + every, ... <= last.
  ReplayBuilder& shoot(int shooter, int target, int first, int every, int last) {
    for (int t = first; t <= last; t += every) replay_.shots.push_back({t, shooter, target, 1});
    return *this;
  }

  Replay build(int frames) {
    Replay r = replay_;
    const int n = static_cast<int>(motions_.size());
    for (int t = 0; t < frames; ++t) {
      Frame f;
      f.tick = t;
      f.resize(n);
      for (int i = 0; i < n; ++i) {
        const UnitState s = motions_[i](t);
        f.px[i] = s.p.x, f.py[i] = s.p.y, f.pz[i] = s.p.z;
        f.vx[i] = s.v.x, f.vy[i] = s.v.y, f.vz[i] = s.v.z;
        f.hx[i] = 1;
        f.hp[i] = s.alive ? 1 : 0;
        f.alive[i] = s.alive;
      }
      r.frames.push_back(std::move(f));
    }
    r.summary.ticks = frames - 1;
    return r;
  }

 private:
  Replay replay_;
  std::vector<Motion> motions_;
};

void expect_finite(const SideBehaviour& b) {
  for (double v : {b.fire_rate, b.contact_share, b.outranging_share, b.shots_moving_away,
                   b.shots_moving_across, b.nearest_over_own_range, b.nearest_over_enemy_range,
                   b.retreat_share, b.surround, b.surround_3d, b.spread_start, b.spread_ratio,
                   b.spread, b.altitude_spread, b.turn_rate, b.tight_turn_share, b.climb_reversals})
    EXPECT_TRUE(std::isfinite(v));
}

using Labels = std::vector<std::string>;

// Three vulture-zealot duels far apart; each zealot chases at its top speed
// and its vulture backs off at the same speed 240 away: inside the vulture's
// 256, outside the zealot's 224. The vultures fire whenever ready.
ReplayBuilder kiting_duels(int shot_every = 11) {
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k) b.add(kVulture, 0, linear({240, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.shoot(k, 3 + k, 1, shot_every, 200);
  return b;
}

TEST(Behaviour, KitingVulturesFireWhileBackingOffOutsideTheZealotsRange) {
  const Behaviour result = analyse_behaviour(kiting_duels().build(201));
  const SideBehaviour& v = result.sides[0];
  EXPECT_EQ(v.label, "kiting");
  EXPECT_EQ(v.labels, Labels{"kiting"});
  EXPECT_EQ(v.units, 3);
  EXPECT_EQ(v.unit_ticks, 3 * 201);
  EXPECT_EQ(v.shots, 3 * 19);
  EXPECT_NEAR(v.shots_moving_away, 1, kTol);
  EXPECT_NEAR(v.contact_share, 1, kTol);
  EXPECT_NEAR(v.outranging_share, 1, kTol);
  EXPECT_NEAR(v.nearest_over_own_range, 240.0 / 256, kTol);
  EXPECT_NEAR(v.nearest_over_enemy_range, 240.0 / 224, kTol);
  EXPECT_NEAR(v.retreat_share, 0, kTol);  // the enemy is in range: backing off, not running
  EXPECT_NEAR(v.fire_rate, 1, kTol);      // 19 shots in 20.1 s of a 1.1 s cooldown, capped
  EXPECT_EQ(v.surround_samples, 0);       // one vulture per zealot
  EXPECT_NEAR(v.spread_ratio, 1, kTol);

  const SideBehaviour& z = result.sides[1];
  EXPECT_EQ(z.label, "none");
  EXPECT_TRUE(z.labels.empty());
  EXPECT_EQ(z.shots, 0);
  EXPECT_NEAR(z.fire_rate, 0, kTol);
  EXPECT_NEAR(z.contact_share, 1, kTol);  // inside the vulture's range throughout
  EXPECT_NEAR(z.outranging_share, 0, kTol);
  EXPECT_NEAR(z.nearest_over_own_range, 240.0 / 224, kTol);
  EXPECT_NEAR(z.nearest_over_enemy_range, 240.0 / 256, kTol);
  EXPECT_NEAR(z.retreat_share, 0, kTol);  // chasing
}

TEST(Behaviour, KitingNeedsEnoughShots) {
  // The same geometry with two shots per vulture: six, too few to call it a tactic.
  const SideBehaviour v = analyse_behaviour(kiting_duels(100).build(201)).sides[0];
  EXPECT_EQ(v.shots, 6);
  EXPECT_NEAR(v.shots_moving_away, 1, kTol);
  EXPECT_NEAR(v.outranging_share, 1, kTol);
  EXPECT_EQ(v.label, "none");
}

TEST(Behaviour, BackingOffInsideTheEnemysRangeIsNotKiting) {
  // As the duels, but 200 apart: inside both ranges, so every shot is traded.
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k) b.add(kVulture, 0, linear({200, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.shoot(k, 3 + k, 1, 11, 200);
  const SideBehaviour v = analyse_behaviour(b.build(201)).sides[0];
  EXPECT_NEAR(v.shots_moving_away, 1, kTol);
  EXPECT_NEAR(v.contact_share, 1, kTol);
  EXPECT_NEAR(v.outranging_share, 0, kTol);
  EXPECT_NEAR(v.nearest_over_enemy_range, 200.0 / 224, kTol);
  EXPECT_EQ(v.label, "none");
}

TEST(Behaviour, AShotTakesTheMoveThatBroughtTheShooterThere) {
  // Two vultures fire in tick 50 from 200 away at static zealots 450 away.
  // Both stop to fire (moving 0 in tick 50); the first was retreating
  // before, the second closing in. The velocity that counts is the one of
  // the frame the target was chosen from (tick 49), not the stop.
  ReplayBuilder b;
  b.add(kVulture, 0, [](int t) {
    const double x = t < 50 ? 400 - 4.0 * t : 200.0;
    return UnitState{{x, 0, 500}, {t < 50 ? -40.0 : 0.0, 0, 0}, true};
  });
  b.add(kVulture, 0, [](int t) {
    const double x = t < 50 ? 4.0 * t : 200.0;
    return UnitState{{x, 2000, 500}, {t < 50 ? 40.0 : 0.0, 0, 0}, true};
  });
  for (int k = 0; k < 2; ++k) b.add(kZealot, 1, linear({450, 2000.0 * k, 500}));
  b.shoot(0, 2, 50, 1, 50).shoot(1, 3, 50, 1, 50);
  const SideBehaviour v = analyse_behaviour(b.build(100)).sides[0];
  EXPECT_EQ(v.shots, 2);
  EXPECT_NEAR(v.shots_moving_away, 0.5, kTol);
}

TEST(Behaviour, OutrangingFromAStandstillIsNotKiting) {
  // The duels' distance, but nobody moves: out of reach, and no running.
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k) b.add(kVulture, 0, linear({240, 2000.0 * k, 500}));
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 2000.0 * k, 500}));
  for (int k = 0; k < 3; ++k) b.shoot(k, 3 + k, 1, 11, 200);
  const SideBehaviour v = analyse_behaviour(b.build(201)).sides[0];
  EXPECT_NEAR(v.outranging_share, 1, kTol);
  EXPECT_NEAR(v.shots_moving_away, 0, kTol);
  EXPECT_NEAR(v.shots_moving_across, 0, kTol);
  // Fighting from out of reach without backing off: standing off.
  EXPECT_EQ(v.labels, Labels{"standoff"});
}

// Three vultures circling their zealots at 240 (inside the vulture's 256,
// outside the zealot's 224), 40 units/s round, firing whenever ready: every
// shot is fired moving across the line to the target, none backing off.
ReplayBuilder circling_duels(double radius, int shot_every) {
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k)
    b.add(kVulture, 0, [=](int t) {
      const double w = 40 / radius, a = w * t * kDt;
      return UnitState{{radius * std::cos(a), 2000.0 * k + radius * std::sin(a), 500},
                       {-40 * std::sin(a), 40 * std::cos(a), 0},
                       true};
    });
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 2000.0 * k, 500}));
  for (int k = 0; k < 3; ++k) b.shoot(k, 3 + k, 1, shot_every, 200);
  return b;
}

TEST(Behaviour, CirclingOutOfReachIsStandingOffNotKiting) {
  const SideBehaviour v = analyse_behaviour(circling_duels(240, 11).build(201)).sides[0];
  EXPECT_NEAR(v.shots_moving_away, 0, kTol);
  EXPECT_NEAR(v.shots_moving_across, 1, kTol);
  EXPECT_NEAR(v.outranging_share, 1, kTol);
  EXPECT_EQ(v.labels, Labels{"standoff"});
}

TEST(Behaviour, StandingOffNeedsToBeOutOfReachAndToFight) {
  // Circling at 200: inside the zealots' 224, every shot traded.
  const SideBehaviour near = analyse_behaviour(circling_duels(200, 11).build(201)).sides[0];
  EXPECT_NEAR(near.outranging_share, 0, kTol);
  EXPECT_EQ(near.label, "none");
  // Out of reach, but two shots a vulture: too few to call it a tactic.
  const SideBehaviour few = analyse_behaviour(circling_duels(240, 100).build(201)).sides[0];
  EXPECT_EQ(few.shots, 6);
  EXPECT_NEAR(few.outranging_share, 1, kTol);
  EXPECT_EQ(few.label, "none");
  // Kiting (out of reach, backing off as it fires) is kiting alone.
  const SideBehaviour kite = analyse_behaviour(kiting_duels().build(201)).sides[0];
  EXPECT_EQ(kite.labels, Labels{"kiting"});
}

TEST(Behaviour, DeadUnitsAreIgnored) {
  // A dead zealot lies 50 from each vulture; only the living count.
  ReplayBuilder b = kiting_duels();
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, dies_at(0, linear({290, 2000.0 * k, 500})));
  const Behaviour result = analyse_behaviour(b.build(201));
  const SideBehaviour& v = result.sides[0];
  EXPECT_EQ(v.label, "kiting");
  EXPECT_NEAR(v.outranging_share, 1, kTol);
  EXPECT_NEAR(v.nearest_over_own_range, 240.0 / 256, kTol);
  EXPECT_EQ(result.sides[1].units, 6);
  EXPECT_EQ(result.sides[1].unit_ticks, 3 * 201);
}

// Six zealots close in on a vulture from the six axis directions at top
// speed, from 602 to 202, then hold.
TEST(Behaviour, ZealotsClosingFromAllSidesEnglobe) {
  const Vec3 c{5000, 5000, 500};
  const std::vector<Vec3> axes = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  ReplayBuilder b;
  b.add(kVulture, 0, linear(c));
  for (const Vec3& a : axes) b.add(kZealot, 1, until(100, linear(c + a * 602, a * -40)));
  for (int k = 1; k <= 6; ++k) b.shoot(k, 0, 95, 13, 199);
  const Behaviour result = analyse_behaviour(b.build(200));
  const SideBehaviour& z = result.sides[1];
  // In zealot range (224) from tick 95: 602 - 4 t <= 224.
  EXPECT_EQ(z.surround_samples, 200 - 95);
  EXPECT_NEAR(z.surround, 1, kTol);
  EXPECT_NEAR(z.surround_3d, 1, 1e-6);
  EXPECT_EQ(z.labels, Labels{"englobing"});
  EXPECT_EQ(z.label, "englobing");
  EXPECT_LT(z.spread_ratio, 1);  // closing in, not spreading

  const SideBehaviour& v = result.sides[0];
  EXPECT_EQ(v.surround_samples, 0);  // one vulture cannot surround anything
  EXPECT_EQ(v.label, "none");
}

TEST(Behaviour, SurroundWeighsBalanceAndDepthSeparately) {
  // Five attackers 200 from the victim: above it and around it at its level.
  const Vec3 c{5000, 5000, 500};
  ReplayBuilder b;
  b.add(kVulture, 0, linear(c));
  for (Vec3 a : std::vector<Vec3>{{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}})
    b.add(kZealot, 1, linear(c + a * 200));
  const SideBehaviour z = analyse_behaviour(b.build(60)).sides[1];
  EXPECT_EQ(z.surround_samples, 60);
  // Mean direction (0, 0, 1/5); second moment diag(2/5, 2/5, 1/5).
  EXPECT_NEAR(z.surround, 0.8, kTol);
  EXPECT_NEAR(z.surround_3d, 0.6, 1e-9);
  EXPECT_EQ(z.label, "englobing");
}

TEST(Behaviour, APincerOrARingOrAOneSidedAttackIsNotEnglobing) {
  const Vec3 c{5000, 5000, 500};
  const double pi = std::acos(-1.0);
  auto surround_of = [&](const std::vector<Vec3>& directions) {
    ReplayBuilder b;
    b.add(kVulture, 0, linear(c));
    for (const Vec3& a : directions) b.add(kZealot, 1, linear(c + a * 200));
    return analyse_behaviour(b.build(60)).sides[1];
  };

  const SideBehaviour pincer = surround_of({{1, 0, 0}, {-1, 0, 0}});
  EXPECT_NEAR(pincer.surround, 1, kTol);     // balanced...
  EXPECT_NEAR(pincer.surround_3d, 0, kTol);  // ...but flat
  EXPECT_EQ(pincer.label, "none");

  std::vector<Vec3> ring;
  for (int k = 0; k < 6; ++k) ring.push_back({std::cos(k * pi / 3), std::sin(k * pi / 3), 0});
  const SideBehaviour circle = surround_of(ring);
  EXPECT_NEAR(circle.surround, 1, 1e-9);
  EXPECT_NEAR(circle.surround_3d, 0, 1e-9);
  EXPECT_EQ(circle.label, "none");

  // Three attackers within 10 degrees of +x: their mean direction is long.
  const double t = 10 * pi / 180;
  const SideBehaviour clump =
      surround_of({{1, 0, 0}, {std::cos(t), std::sin(t), 0}, {std::cos(t), 0, std::sin(t)}});
  EXPECT_EQ(clump.surround_samples, 60);
  EXPECT_LT(clump.surround, 0.02);
  EXPECT_EQ(clump.label, "none");

  // Five attackers in a cone of 45 degrees about +x: deep, but all on one side.
  const double h = std::sqrt(0.5);
  const SideBehaviour cone = surround_of({{1, 0, 0}, {h, h, 0}, {h, -h, 0}, {h, 0, h}, {h, 0, -h}});
  EXPECT_NEAR(cone.surround, 1 - (1 + 4 * h) / 5, 1e-9);
  EXPECT_NEAR(cone.surround_3d, 0.6, 1e-9);  // second moment diag(3/5, 1/5, 1/5)
  EXPECT_EQ(cone.label, "none");
}

// Vultures 400 ahead of their zealots, 100 apart, run from zealots chasing at
// top speed (40). By default they run straight at top speed (64): the gap
// grows by 2.4 a tick. `veer` turns the outer two away from the middle at the
// same speed, (50, +-40, 0), the middle one keeping pace at (50, 0, 0), so the
// line fans out. Nobody fires.
ReplayBuilder fleeing_vultures(bool veer = false) {
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k) {
    const Vec3 v = veer ? Vec3{50, 40.0 * (k - 1), 0} : Vec3{64, 0, 0};
    b.add(kVulture, 0, linear({400, 100.0 * k, 500}, v));
  }
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 100.0 * k, 500}, {40, 0, 0}));
  return b;
}

TEST(Behaviour, VulturesRunningFromZealotsWithoutFiringFlee) {
  const Behaviour result = analyse_behaviour(fleeing_vultures().build(101));
  const SideBehaviour& v = result.sides[0];
  EXPECT_EQ(v.labels, Labels{"fleeing"});
  EXPECT_EQ(v.label, "fleeing");
  EXPECT_EQ(v.shots, 0);
  EXPECT_NEAR(v.fire_rate, 0, kTol);
  EXPECT_NEAR(v.shots_moving_away, 0, kTol);
  EXPECT_NEAR(v.retreat_share, 1, kTol);
  EXPECT_NEAR(v.contact_share, 0, kTol);
  EXPECT_NEAR(v.outranging_share, 0, kTol);
  // Mean gap over ticks 0..100: 400 + 2.4 x 50.
  EXPECT_NEAR(v.nearest_over_own_range, 520.0 / 256, 1e-9);
  EXPECT_NEAR(v.nearest_over_enemy_range, 520.0 / 224, 1e-9);
  EXPECT_NEAR(v.spread_ratio, 1, kTol);

  const SideBehaviour& z = result.sides[1];
  EXPECT_NEAR(z.retreat_share, 0, kTol);
  EXPECT_EQ(z.label, "none");
}

TEST(Behaviour, AFewPartingShotsDoNotMakeFleeingKiting) {
  // The kiting duels for 10 s with a shot every 3.3 s, then the vultures run
  // at top speed for 90 s: twelve shots, all backing off from outside the
  // zealots' reach, but at 4% of the weapons' rate.
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k)
    b.add(kVulture, 0, [k](int t) {
      const double x = t <= 100 ? 240 + 4.0 * t : 640 + 6.4 * (t - 100);
      return UnitState{{x, 2000.0 * k, 500}, {t <= 100 ? 40.0 : 64.0, 0, 0}};
    });
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.shoot(k, 3 + k, 1, 33, 100);
  const SideBehaviour v = analyse_behaviour(b.build(1001)).sides[0];
  EXPECT_EQ(v.shots, 12);
  EXPECT_NEAR(v.shots_moving_away, 1, kTol);
  EXPECT_NEAR(v.outranging_share, 1, kTol);  // in contact only while 240 to 256 apart
  EXPECT_NEAR(v.fire_rate, 12 / (3 * 1001 * kDt / 1.1), 1e-9);
  // Out of own range from tick 107 (240 + 2.4 (t - 100) > 256): running, not backing off.
  EXPECT_NEAR(v.retreat_share, (1001 - 107) / 1001.0, kTol);
  EXPECT_EQ(v.labels, Labels{"fleeing"});
}

TEST(Behaviour, StandingOffOrDriftingAwayIsNotFleeing) {
  for (double speed : {0.0, 5.0}) {  // 5 < a tenth of the vulture's 64
    ReplayBuilder b;
    for (int k = 0; k < 3; ++k) b.add(kVulture, 0, linear({600, 1000.0 * k, 500}, {speed, 0, 0}));
    for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 1000.0 * k, 500}));
    const SideBehaviour v = analyse_behaviour(b.build(101)).sides[0];
    EXPECT_NEAR(v.retreat_share, 0, kTol) << speed;
    EXPECT_EQ(v.label, "none") << speed;
  }
}

TEST(Behaviour, ScatteringWhileRunningIsFleeingFirstAndDispersingToo) {
  const SideBehaviour v = analyse_behaviour(fleeing_vultures(true).build(101)).sides[0];
  EXPECT_EQ(v.labels, (Labels{"fleeing", "dispersing"}));
  EXPECT_EQ(v.label, "fleeing");
  EXPECT_NEAR(v.retreat_share, 1, kTol);
  // The outer two at +-(100 + 4 t) from the middle one: RMS sqrt(2/3) (100 + 4 t),
  // whose mean over ticks 0..100 is that at t = 50, three times the start.
  EXPECT_NEAR(v.spread_start, std::sqrt(2.0 / 3) * 100, 1e-9);
  EXPECT_NEAR(v.spread_ratio, 3, 1e-9);
}

TEST(Behaviour, ZealotsBurstingOutOfAClumpDisperse) {
  // Six zealots 50 from their centre run outward along the axes at top speed
  // (4 a tick); a vulture watches from 10000 away.
  const Vec3 c{5000, 5000, 500};
  const std::vector<Vec3> axes = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  ReplayBuilder b;
  b.add(kVulture, 0, linear(c + Vec3{10000, 0, 0}));
  for (const Vec3& a : axes) b.add(kZealot, 1, linear(c + a * 50, a * 40));
  const Behaviour result = analyse_behaviour(b.build(101));
  const SideBehaviour& z = result.sides[1];
  EXPECT_NEAR(z.spread_start, 50, kTol);
  EXPECT_NEAR(z.spread_ratio, (50 + 4 * 50) / 50.0, 1e-9);  // mean radius at t = 50
  EXPECT_NEAR(z.retreat_share, 1.0 / 6, kTol);  // only the one running straight from the vulture
  EXPECT_EQ(z.labels, Labels{"dispersing"});
  EXPECT_EQ(z.label, "dispersing");
  EXPECT_EQ(result.sides[0].label, "none");
  EXPECT_NEAR(result.sides[0].spread_ratio, 0, kTol);  // a single unit has no spread

  // Three seconds of the same burst: already twice as spread, but too short.
  const SideBehaviour brief = analyse_behaviour(b.build(30)).sides[1];
  EXPECT_NEAR(brief.spread_ratio, (50 + 4 * 14.5) / 50, 1e-9);
  EXPECT_EQ(brief.label, "none");
}

TEST(Behaviour, SpreadCountsOnlyFramesWithTwoLivingUnits) {
  // Two zealots 100 apart; one dies at tick 50 and the other stands alone.
  ReplayBuilder b;
  b.add(kVulture, 0, linear({5000, 0, 500}));
  b.add(kZealot, 1, linear({0, 0, 500}));
  b.add(kZealot, 1, dies_at(50, linear({0, 100, 500})));
  const SideBehaviour z = analyse_behaviour(b.build(100)).sides[1];
  EXPECT_NEAR(z.spread_start, 50, kTol);
  EXPECT_NEAR(z.spread_ratio, 1, kTol);  // a lone unit's spread of 0 is no spread
}

// A horizontal circle of `radius` around `centre` at `speed`, anticlockwise
// from angle 0, at the centre's altitude.
Motion circle(Vec3 centre, double radius, double speed) {
  return [=](int tick) {
    const double w = speed / radius, a = w * tick * kDt;
    return UnitState{centre + Vec3{radius * std::cos(a), radius * std::sin(a), 0},
                     Vec3{-speed * std::sin(a), speed * std::cos(a), 0}};
  };
}

TEST(Behaviour, TurningRateAndTightTurnsOfCirclingUnits) {
  // Zealots at top speed (40) on circles of radius 100 (inside their 224
  // range: tight) and 400 (not); a vulture flies straight; one zealot crawls
  // on a circle of radius 10 at 2, below a tenth of its top speed: no heading.
  ReplayBuilder b;
  b.add(kVulture, 0, linear({20000, 0, 500}, {64, 0, 0}));
  b.add(kZealot, 1, circle({0, 0, 500}, 100, 40));
  b.add(kZealot, 1, circle({0, 3000, 500}, 400, 40));
  b.add(kZealot, 1, circle({0, 6000, 500}, 10, 2));
  const Behaviour result = analyse_behaviour(b.build(101));
  const SideBehaviour& v = result.sides[0];
  EXPECT_EQ(v.turn_samples, 100);
  EXPECT_NEAR(v.turn_rate, 0, kTol);
  EXPECT_NEAR(v.tight_turn_share, 0, kTol);
  const SideBehaviour& z = result.sides[1];
  EXPECT_EQ(z.turn_samples, 200);  // the crawler's 100 pairs of frames do not count
  EXPECT_NEAR(z.turn_rate, (40.0 / 100 + 40.0 / 400) / 2, 1e-9);
  EXPECT_NEAR(z.tight_turn_share, 0.5, kTol);
  // Turning either way is the same turn.
  ReplayBuilder mirrored;
  mirrored.add(kVulture, 0, linear({20000, 0, 500}, {64, 0, 0}));
  mirrored.add(kZealot, 1, [](int tick) {
    UnitState s = circle({0, 0, 500}, 100, 40)(tick);
    s.p.y = -s.p.y, s.v.y = -s.v.y;
    return s;
  });
  const SideBehaviour m = analyse_behaviour(mirrored.build(101)).sides[1];
  EXPECT_NEAR(m.turn_rate, 0.4, 1e-9);
  EXPECT_NEAR(m.tight_turn_share, 1, kTol);
}

TEST(Behaviour, ClimbReversalsAndAltitudeSpread) {
  // A vulture climbing and diving at 2 per second, changing every second
  // (ten ticks), and one climbing steadily; zealots 200 apart in altitude
  // that never climb. 200 frames: 199 pairs of frames of 0.1 s.
  auto zigzag = [](int tick) {
    const double vz = (tick / 10) % 2 == 0 ? 2.0 : -2.0;
    return UnitState{Vec3{0, 0, 500}, Vec3{30, 0, vz}};
  };
  ReplayBuilder b;
  b.add(kVulture, 0, zigzag);
  b.add(kVulture, 0, linear({0, 100, 500}, {30, 0, 2}));
  b.add(kZealot, 1, linear({3000, 0, 400}));
  b.add(kZealot, 1, linear({3000, 0, 600}));
  const Behaviour result = analyse_behaviour(b.build(200));
  // The zigzag reverses at ticks 10, 20, ..., 190: 19 times in 19.9 s of two units.
  EXPECT_NEAR(result.sides[0].climb_reversals, 60.0 * 19 / (2 * 19.9), 1e-9);
  EXPECT_NEAR(result.sides[1].climb_reversals, 0, kTol);
  EXPECT_NEAR(result.sides[1].altitude_spread, 100, 1e-9);
  EXPECT_NEAR(result.sides[1].spread, 100, 1e-9);
  // A reversal needs a living enemy in the later frame, as every metric does.
  ReplayBuilder alone;
  alone.add(kVulture, 0, zigzag);
  alone.add(kZealot, 1, dies_at(1, linear({3000, 0, 400})));
  EXPECT_NEAR(analyse_behaviour(alone.build(200)).sides[0].climb_reversals, 0, kTol);
}

TEST(Behaviour, SummariesCountLabelsAndTakeMedians) {
  std::vector<Behaviour> four(4);
  const double turns[] = {0.3, 0.1, 0.4, 0.2};
  const char* labels[] = {"kiting", "none", "kiting", "standoff"};
  for (int k = 0; k < 4; ++k) {
    four[k].sides[0].turn_rate = turns[k];
    four[k].sides[0].label = labels[k];
    four[k].sides[1].climb_reversals = 10.0 * k;
    four[k].sides[1].label = "none";
  }
  const auto s = summarise_behaviour(four);
  EXPECT_EQ(s[0].replays, 4);
  EXPECT_NEAR(s[0].turn_rate, 0.25, kTol);  // an even count: the mean of the middle two
  EXPECT_NEAR(s[1].climb_reversals, 15, kTol);
  EXPECT_EQ(s[0].labels.at("kiting"), 2);
  EXPECT_EQ(label_counts(s[0]), "kiting 2, none 1, standoff 1");
  EXPECT_EQ(label_counts(s[1]), "none 4");
  four.pop_back();
  EXPECT_NEAR(summarise_behaviour(four)[0].turn_rate, 0.3, kTol);  // odd: the middle one
  const auto none = summarise_behaviour({});
  EXPECT_EQ(none[0].replays, 0);
  EXPECT_EQ(label_counts(none[0]), "none");
}

TEST(Behaviour, HeadOnBrawlIsLabelledNone) {
  // Two lines of three close head-on at 20 each until 150 apart, then stand
  // and trade fire at full rate for 20 s.
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k)
    b.add(kVulture, 0, until(100, linear({0, 30.0 * (k - 1), 500}, {20, 0, 0})));
  for (int k = 0; k < 3; ++k)
    b.add(kZealot, 1, until(100, linear({550, 30.0 * (k - 1), 500}, {-20, 0, 0})));
  for (int k = 0; k < 3; ++k) {
    b.shoot(k, 3 + k, 75, 11, 300);  // in vulture range (256) from tick 74
    b.shoot(3 + k, k, 82, 13, 300);  // in zealot range (224) from tick 82
  }
  const Behaviour result = analyse_behaviour(b.build(301));
  for (int side = 0; side < 2; ++side) {
    const SideBehaviour& s = result.sides[side];
    EXPECT_EQ(s.label, "none") << side;
    EXPECT_TRUE(s.labels.empty()) << side;
    EXPECT_NEAR(s.shots_moving_away, 0, kTol) << side;
    EXPECT_NEAR(s.retreat_share, 0, kTol) << side;
    EXPECT_NEAR(s.spread_ratio, 1, kTol) << side;
    EXPECT_GT(s.fire_rate, 0.5) << side;
    EXPECT_GT(s.surround_samples, 0) << side;
    EXPECT_LT(s.surround, 0.1) << side;  // all the attackers of a victim stand on one side of it
  }
  // The vultures outrange the zealots only in the 8 ticks (74..81) of the
  // approach between the two ranges: 8 of their 227 contact ticks each.
  EXPECT_NEAR(result.sides[0].outranging_share, 8.0 / 227, kTol);
  EXPECT_NEAR(result.sides[1].outranging_share, 0, kTol);
}

TEST(Behaviour, TooShortToShowATactic) {
  // Each label's geometry, cut below its minimum sample.
  ReplayBuilder kite = kiting_duels(1000);                    // a shot in tick 1
  for (int k = 0; k < 3; ++k) kite.shoot(k, 3 + k, 2, 1, 4);  // and 2..4: 12 in all
  const SideBehaviour k6 = analyse_behaviour(kite.build(6)).sides[0];
  EXPECT_EQ(k6.shots, 12);
  EXPECT_NEAR(k6.outranging_share, 1, kTol);
  EXPECT_NEAR(k6.shots_moving_away, 1, kTol);
  EXPECT_EQ(k6.label, "none");  // 18 contact unit-ticks < 20

  const Vec3 c{5000, 5000, 500};
  ReplayBuilder globe;
  globe.add(kVulture, 0, linear(c));
  for (Vec3 a :
       std::vector<Vec3>{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}})
    globe.add(kZealot, 1, linear(c + a * 200));
  const SideBehaviour g9 = analyse_behaviour(globe.build(9)).sides[1];
  EXPECT_EQ(g9.surround_samples, 9);
  EXPECT_NEAR(g9.surround, 1, kTol);
  EXPECT_EQ(g9.label, "none");  // 9 samples < 10

  const SideBehaviour f16 = analyse_behaviour(fleeing_vultures().build(16)).sides[0];
  EXPECT_EQ(f16.unit_ticks, 48);
  EXPECT_NEAR(f16.retreat_share, 1, kTol);
  EXPECT_EQ(f16.label, "none");  // 48 unit-ticks < 50
}

TEST(Behaviour, SideDeadFromTickOne) {
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k) b.add(kVulture, 0, linear({0, 100.0 * k, 500}));
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, dies_at(1, linear({200, 100.0 * k, 500})));
  b.shoot(0, 3, 1, 1, 1).shoot(1, 4, 1, 1, 1).shoot(2, 5, 1, 1, 1);
  const Behaviour result = analyse_behaviour(b.build(50));
  const SideBehaviour& v = result.sides[0];
  const SideBehaviour& z = result.sides[1];
  expect_finite(v);
  expect_finite(z);
  EXPECT_EQ(v.unit_ticks, 3);  // only frame 0 has an enemy
  EXPECT_EQ(z.unit_ticks, 3);
  EXPECT_EQ(v.shots, 3);
  EXPECT_NEAR(v.fire_rate, 1, kTol);     // 3 shots in 3 unit-ticks, capped
  EXPECT_NEAR(z.spread_ratio, 1, kTol);  // one frame with two or more alive
  EXPECT_EQ(v.label, "none");
  EXPECT_EQ(z.label, "none");
}

TEST(Behaviour, EmptyAndSingleUnitReplaysGiveZeros) {
  const Behaviour empty = analyse_behaviour(Replay{});
  for (const SideBehaviour& s : empty.sides) {
    expect_finite(s);
    EXPECT_EQ(s.units, 0);
    EXPECT_EQ(s.unit_ticks, 0);
    EXPECT_EQ(s.label, "none");
  }

  ReplayBuilder b;
  b.add(kVulture, 0, linear({0, 0, 500}, {10, 0, 0}));
  b.add(kZealot, 1, linear({300, 0, 500}));
  const Behaviour single = analyse_behaviour(b.build(80));
  for (const SideBehaviour& s : single.sides) {
    expect_finite(s);
    EXPECT_EQ(s.units, 1);
    EXPECT_EQ(s.unit_ticks, 80);
    EXPECT_EQ(s.shots, 0);
    EXPECT_NEAR(s.shots_moving_away, 0, kTol);
    EXPECT_NEAR(s.spread_start, 0, kTol);
    EXPECT_NEAR(s.spread_ratio, 0, kTol);
    EXPECT_EQ(s.surround_samples, 0);
    EXPECT_NEAR(s.surround, 0, kTol);
    EXPECT_EQ(s.label, "none");
  }
}

TEST(Behaviour, CoincidentUnitsAndMalformedEventsDoNotBreakIt) {
  ReplayBuilder b;
  for (int k = 0; k < 2; ++k) b.add(kVulture, 0, linear({0, 0, 500}));
  for (int k = 0; k < 2; ++k) b.add(kZealot, 1, linear({0, 0, 500}));
  b.shoot(0, 2, 1, 1, 5);
  Replay r = b.build(10);
  r.shots.push_back({3, -1, 2, 1});  // no such shooter: ignored
  r.shots.push_back({3, 1, 99, 1});  // no such target: counted, no geometry
  r.shots.push_back({0, 1, 2, 1});   // no frame before tick 0
  r.shots.push_back({50, 1, 2, 1});  // past the last frame
  r.frames[4].px.pop_back();         // a truncated frame is skipped
  const Behaviour result = analyse_behaviour(r);
  for (const SideBehaviour& s : result.sides) {
    expect_finite(s);
    EXPECT_EQ(s.unit_ticks, 2 * 9);
    EXPECT_NEAR(s.contact_share, 1, kTol);
    EXPECT_EQ(s.surround_samples, 0);  // no direction to a coincident attacker
  }
  EXPECT_EQ(result.sides[0].shots, 8);
  EXPECT_NEAR(result.sides[0].shots_moving_away, 0, kTol);
}

// Every metric of two behaviours, bit for bit.
void expect_same(const SideBehaviour& a, const SideBehaviour& b) {
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.unit_ticks, b.unit_ticks);
  EXPECT_EQ(a.shots, b.shots);
  EXPECT_EQ(a.surround_samples, b.surround_samples);
  const double av[] = {a.fire_rate,
                       a.contact_share,
                       a.outranging_share,
                       a.shots_moving_away,
                       a.nearest_over_own_range,
                       a.nearest_over_enemy_range,
                       a.retreat_share,
                       a.surround,
                       a.surround_3d,
                       a.spread_start,
                       a.spread_ratio};
  const double bv[] = {b.fire_rate,
                       b.contact_share,
                       b.outranging_share,
                       b.shots_moving_away,
                       b.nearest_over_own_range,
                       b.nearest_over_enemy_range,
                       b.retreat_share,
                       b.surround,
                       b.surround_3d,
                       b.spread_start,
                       b.spread_ratio};
  for (std::size_t k = 0; k < std::size(av); ++k) EXPECT_EQ(av[k], bv[k]) << "metric " << k;
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.label, b.label);
}

// Side 0 of several types: the kiting duels' three vultures, and three
// zealots of its own 20000 away running from the enemy at top speed without
// firing. Side 1: the duels' three chasing zealots.
ReplayBuilder mixed_kiters_and_runners() {
  ReplayBuilder b;
  for (int k = 0; k < 3; ++k) b.add(kVulture, 0, linear({240, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.add(kZealot, 0, linear({0, 20000 + 100.0 * k, 500}, {0, 40, 0}));
  for (int k = 0; k < 3; ++k) b.add(kZealot, 1, linear({0, 2000.0 * k, 500}, {40, 0, 0}));
  for (int k = 0; k < 3; ++k) b.shoot(k, 6 + k, 1, 11, 200);
  return b;
}

TEST(Behaviour, EachTypeOfAMixedSideIsLabelledOnItsOwn) {
  const Replay replay = mixed_kiters_and_runners().build(201);
  const Behaviour result = analyse_behaviour(replay);
  ASSERT_EQ(result.types[0].size(), 2u);
  EXPECT_EQ(result.types[0][0].type, kVulture);
  EXPECT_EQ(result.types[0][1].type, kZealot);
  const SideBehaviour& vultures = result.types[0][0].behaviour;
  const SideBehaviour& runners = result.types[0][1].behaviour;
  EXPECT_EQ(vultures.units, 3);
  EXPECT_EQ(vultures.shots, 3 * 19);
  EXPECT_EQ(vultures.labels, Labels{"kiting"});
  EXPECT_EQ(runners.units, 3);
  EXPECT_EQ(runners.shots, 0);
  EXPECT_NEAR(runners.retreat_share, 1, kTol);
  EXPECT_NEAR(runners.contact_share, 0, kTol);
  EXPECT_EQ(runners.labels, Labels{"fleeing"});
  // The side as a whole fights (the vultures' shots over both types'
  // weapons: above a tenth), so it is not fleeing; its contact is the
  // vultures', all out of the zealots' reach.
  const SideBehaviour& side = result.sides[0];
  EXPECT_EQ(side.units, 6);
  EXPECT_EQ(side.unit_ticks, 6 * 201);
  EXPECT_NEAR(side.fire_rate, 57 / (3 * 201 * kDt / 1.1 + 3 * 201 * kDt / 1.24), 1e-9);
  EXPECT_EQ(side.labels, Labels{"kiting"});
  // A side of one type has the one entry, equal to the side.
  ASSERT_EQ(result.types[1].size(), 1u);
  EXPECT_EQ(result.types[1][0].type, kZealot);
  expect_same(result.types[1][0].behaviour, result.sides[1]);
  // As a viewer is told it: type by type for the mixed side only.
  EXPECT_EQ(behaviour_text(result, replay.meta, 0), "FVulture kiting, FZealot fleeing");
  EXPECT_EQ(behaviour_text(result, replay.meta, 1), result.sides[1].label);
}

TEST(Behaviour, ATypeIsMeasuredAsIfItWereTheWholeSide) {
  // The vultures of the mixed side measure exactly as the duels' vultures
  // alone, the side's runners being neither enemies nor attackers; and the
  // runners as a side of runners alone.
  const Behaviour mixed = analyse_behaviour(mixed_kiters_and_runners().build(201));
  expect_same(mixed.types[0][0].behaviour, analyse_behaviour(kiting_duels().build(201)).sides[0]);
  ReplayBuilder runners;
  for (int k = 0; k < 3; ++k)
    runners.add(kZealot, 0, linear({0, 20000 + 100.0 * k, 500}, {0, 40, 0}));
  for (int k = 0; k < 3; ++k) runners.add(kZealot, 1, linear({0, 2000.0 * k, 500}, {40, 0, 0}));
  expect_same(mixed.types[0][1].behaviour, analyse_behaviour(runners.build(201)).sides[0]);
}

TEST(Behaviour, SurroundOfATypeCountsOnlyItsOwnAttackers) {
  // A vulture between two zealots of side 1 at +-x and a vulture of side 1
  // above it: the zealots pincer it (a pair: surround 1, in one line: 3D 0),
  // the whole side has three attackers around it.
  const Vec3 c{5000, 5000, 500};
  ReplayBuilder b;
  b.add(kVulture, 0, linear(c));
  b.add(kZealot, 1, linear(c + Vec3{200, 0, 0}));
  b.add(kZealot, 1, linear(c + Vec3{-200, 0, 0}));
  b.add(kVulture, 1, linear(c + Vec3{0, 0, 200}));
  const Behaviour result = analyse_behaviour(b.build(20));
  ASSERT_EQ(result.types[1].size(), 2u);
  const SideBehaviour& zealots = result.types[1][1].behaviour;
  const SideBehaviour& vulture = result.types[1][0].behaviour;
  EXPECT_EQ(zealots.surround_samples, 20);
  EXPECT_NEAR(zealots.surround, 1, kTol);
  EXPECT_NEAR(zealots.surround_3d, 0, 1e-9);
  EXPECT_EQ(vulture.surround_samples, 0);  // one attacker surrounds nothing
  EXPECT_EQ(result.sides[1].surround_samples, 20);
  EXPECT_NEAR(result.sides[1].surround, 1 - 1.0 / 3, 1e-9);
}

}  // namespace
}  // namespace micro3d::replay
