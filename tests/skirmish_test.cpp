// Whole skirmishes: determinism, the end conditions, objectives, what an
// observer sees, the baseline closing on a target, and kiting.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <span>
#include <string>

#include "base/rng.hpp"
#include "sim/chromosome.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using test::place;

ControllerParams random_controller(std::uint64_t seed) {
  Rng rng(seed);
  Chromosome c;
  for (auto& b : c) b = static_cast<std::uint8_t>(rng.next() >> 63);
  return decode(c);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Skirmish, SameInputsGiveBitIdenticalRuns) {
  const SimConfig& c = test::paper_config();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const SkirmishModel model = test::paper_model(random_controller(seed), c.baseline);
    for (const char* name : {"clump-vs-clump", "zealot-cloud", "random"}) {
      const auto units = place_units(find_scenario(c, name), seed);
      Skirmish a(model, units), b(model, units);
      a.run();
      b.run();
      const SkirmishState &sa = a.state(), &sb = b.state();
      EXPECT_EQ(sa.tick, sb.tick);
      for (auto member : {&SkirmishState::px, &SkirmishState::py, &SkirmishState::pz,
                          &SkirmishState::vx, &SkirmishState::hp, &SkirmishState::cooldown})
        EXPECT_TRUE(same_bits(sa.*member, sb.*member)) << name;
      EXPECT_EQ(a.outcome().damage_done, b.outcome().damage_done);
      EXPECT_EQ(a.outcome().survival, b.outcome().survival);
    }
  }
}

TEST(Skirmish, EndsAtTheTickLimitOrWhenASideIsGone) {
  const SimConfig& c = test::paper_config();
  SkirmishModel model = test::paper_model(test::zero_controller(), test::zero_controller());
  model.world.tick_limit = 37;
  // Nobody moves and nobody is in range: the limit ends it.
  const Outcome still = run_skirmish(model, find_scenario(c, "clump-vs-clump"), 1);
  EXPECT_EQ(still.ticks, 37);
  EXPECT_EQ(still.winner, -1);
  EXPECT_EQ(still.damage_done, 0.0);
  EXPECT_EQ(still.survival, 1.0);
  // The baseline against vultures in the middle of a zealot cloud: over soon.
  const Outcome fight =
      run_skirmish(test::paper_model(c.baseline, c.baseline), find_scenario(c, "zealot-cloud"), 1);
  EXPECT_LT(fight.ticks, c.world.tick_limit);
  EXPECT_TRUE(fight.alive[kPlayer] == 0 || fight.alive[kOpponent] == 0);
  EXPECT_EQ(fight.winner, fight.alive[kPlayer] == 0 ? kOpponent : kPlayer);
}

// Steps to the end without run(), so without its early stop.
Outcome step_to_the_end(Skirmish& s) {
  while (!s.finished()) s.step();
  return s.outcome();
}

void expect_same_outcome(const Outcome& a, const Outcome& b, const std::string& what) {
  EXPECT_EQ(a.ticks, b.ticks) << what;
  EXPECT_EQ(a.alive, b.alive) << what;
  EXPECT_EQ(a.winner, b.winner) << what;
  for (int side = 0; side < kSideCount; ++side)
    EXPECT_EQ(std::memcmp(&a.damage_dealt[side], &b.damage_dealt[side], sizeof(double)), 0)
        << what << " side " << side;
  EXPECT_EQ(std::memcmp(&a.damage_done, &b.damage_done, sizeof(double)), 0) << what;
  EXPECT_EQ(std::memcmp(&a.survival, &b.survival, sizeof(double)), 0) << what;
}

TEST(Skirmish, RunStopsOnceNoShotCanComeAndGivesTheFullRunsOutcome) {
  static const SimConfig fastecslent = load_sim_config(MICRO3D_TEST_CONFIG_DIR "/fastecslent");
  for (const SimConfig* c : {&test::paper_config(), &test::default_config(), &fastecslent}) {
    int stopped_early = 0, checked = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      SkirmishModel model;
      model.world = c->world;
      model.types = c->units;
      model.controllers = {random_controller(100 + seed), c->baseline};
      for (const char* name : {"random", "clump-vs-clump", "zealot-cloud"}) {
        const auto units = place_units(find_scenario(*c, name), seed);
        Skirmish quick(model, units), full(model, units);
        const Outcome a = quick.run();
        const Outcome b = step_to_the_end(full);
        expect_same_outcome(a, b, c->dir + " " + name + " seed " + std::to_string(seed));
        ++checked;
        if (quick.state().tick < b.ticks) {
          ++stopped_early;
          // Where it stopped, no weapon fired again in the full run.
          EXPECT_TRUE(quick.out_of_reach_until_limit());
          EXPECT_EQ(b.ticks, c->world.tick_limit);
        }
      }
    }
    // The cases must include stops, or the equality above says nothing.
    EXPECT_GT(stopped_early, 0) << c->dir << ": none of " << checked << " stopped early";
  }
}

TEST(Skirmish, OutOfReachIsTheClosingBoundOfTheTicksLeft) {
  const SimConfig& c = test::paper_config();
  const int vt = find_unit_type(c.units, "FVulture"), zt = find_unit_type(c.units, "FZealot");
  const UnitType &vulture = c.units[vt], &zealot = c.units[zt];
  SkirmishModel model = test::paper_model(test::zero_controller(), test::zero_controller());
  // One vulture and one zealot, still, d apart: they could close by
  // (max_speed sum) x dt a tick, so reach + ticks left x that.
  const double per_tick = (vulture.max_speed + zealot.max_speed) * model.world.dt;
  for (const int ticks_left : {10, 100}) {
    model.world.tick_limit = ticks_left;
    const double bound = vulture.weapon_range + ticks_left * per_tick + 1.0;
    const std::vector<UnitPlacement> near = {place(0, vt, 0, 0, 100),
                                             place(1, zt, bound - 0.5, 0, 100)};
    const std::vector<UnitPlacement> far = {place(0, vt, 0, 0, 100),
                                            place(1, zt, bound + 0.5, 0, 100)};
    EXPECT_FALSE(Skirmish(model, near).out_of_reach_until_limit()) << ticks_left;
    EXPECT_TRUE(Skirmish(model, far).out_of_reach_until_limit()) << ticks_left;
    // The height between them does not count: only the horizontal distance.
    const std::vector<UnitPlacement> above = {place(0, vt, 0, 0, 0),
                                              place(1, zt, bound - 0.5, 0, 1000)};
    EXPECT_FALSE(Skirmish(model, above).out_of_reach_until_limit()) << ticks_left;
    // A position the bound cannot reason about never lets it stop.
    const std::vector<UnitPlacement> lost = {
        place(0, vt, std::numeric_limits<double>::quiet_NaN(), 0, 100),
        place(1, zt, bound + 0.5, 0, 100)};
    EXPECT_FALSE(Skirmish(model, lost).out_of_reach_until_limit()) << ticks_left;
    // run() still reports the whole run: ticks at the limit, nothing dealt.
    Skirmish s(model, far);
    const Outcome o = s.run();
    EXPECT_EQ(o.ticks, ticks_left);
    EXPECT_EQ(o.damage_dealt[0], 0.0);
    EXPECT_LT(s.state().tick, ticks_left);
  }
}

struct Ledger : SkirmishObserver {
  int starts = 0, ticks = 0, ends = 0;
  std::array<double, 2> dealt{};
  int deaths = 0;
  void on_start(const SkirmishModel&, const SkirmishState&) override { ++starts; }
  void on_tick(const SkirmishModel&, const SkirmishState& s) override {
    ++ticks;
    for (const auto& shot : s.shots) {
      EXPECT_EQ(shot.tick, s.tick - 1);
      EXPECT_NE(s.side[shot.shooter], s.side[shot.target]);
      dealt[s.side[shot.shooter]] += shot.damage;
    }
    deaths += static_cast<int>(s.deaths.size());
  }
  void on_end(const SkirmishModel&, const SkirmishState&, const Outcome&) override { ++ends; }
};

// Gives back, for every unit, the desired speed the law derives from the
// fields' own direction: a step with it must be a plain step.
class LawsOwnSpeeds : public SteeringOverride {
 public:
  const Skirmish* skirmish = nullptr;
  void steer(const SkirmishState& state, std::span<double> fx, std::span<double> fy,
             std::span<double> fz, std::span<double> desired_speed) override {
    for (int i = 0; i < state.unit_count; ++i)
      desired_speed[i] = skirmish->law_desired_speed(i, fx[i], fy[i], fz[i]);
  }
};

// Asks the player's units for speed 0, whatever the fields say.
class HoldThePlayer : public SteeringOverride {
 public:
  void steer(const SkirmishState& state, std::span<double>, std::span<double>, std::span<double>,
             std::span<double> desired_speed) override {
    for (int i = state.side_begin[kPlayer]; i < state.side_end[kPlayer]; ++i) desired_speed[i] = 0;
  }
};

TEST(Skirmish, ASteeringOverrideSetsDesiredSpeeds) {
  static const SimConfig fastecslent = load_sim_config(MICRO3D_TEST_CONFIG_DIR "/fastecslent");
  for (const SimConfig* c : {&test::paper_config(), &test::default_config(), &fastecslent}) {
    SkirmishModel model;
    model.world = c->world;
    model.types = c->units;
    model.controllers = {random_controller(4), c->baseline};
    const auto units = place_units(find_scenario(*c, "clump-vs-clump"), 3);
    Skirmish plain(model, units), given(model, units), held(model, units);
    LawsOwnSpeeds own;
    own.skirmish = &given;
    HoldThePlayer hold;
    while (!plain.finished()) {
      plain.step();
      given.step(&own);
      if (!held.finished()) held.step(&hold);
    }
    EXPECT_TRUE(given.finished());
    const SkirmishState &a = plain.state(), &b = given.state(), &h = held.state();
    for (auto member :
         {&SkirmishState::px, &SkirmishState::py, &SkirmishState::pz, &SkirmishState::vx,
          &SkirmishState::speed, &SkirmishState::hp, &SkirmishState::cooldown})
      EXPECT_TRUE(same_bits(a.*member, b.*member)) << c->dir;
    EXPECT_EQ(plain.outcome().damage_done, given.outcome().damage_done) << c->dir;
    // Held, the player's units never left their ground positions; the
    // opponent's came to them.
    ASSERT_GT(h.tick, 10) << c->dir;
    for (int i = h.side_begin[kPlayer]; i < h.side_end[kPlayer]; ++i) {
      EXPECT_EQ(h.px[i], units[i].position.x()) << c->dir << " unit " << i;
      EXPECT_EQ(h.py[i], units[i].position.y()) << c->dir << " unit " << i;
    }
    int moved = 0;
    for (int i = h.side_begin[kOpponent]; i < h.side_end[kOpponent]; ++i)
      moved += h.px[i] != units[i].position.x();
    EXPECT_GT(moved, 0) << c->dir;
  }
}

TEST(Skirmish, ObserverSeesEveryTickAndEveryShot) {
  const SimConfig& c = test::paper_config();
  const SkirmishModel model = test::paper_model(random_controller(9), c.baseline);
  const auto units = place_units(find_scenario(c, "random"), 5);
  Skirmish s(model, units);
  Ledger ledger;
  const Outcome o = s.run(&ledger);
  EXPECT_EQ(ledger.starts, 1);
  EXPECT_EQ(ledger.ends, 1);
  EXPECT_EQ(ledger.ticks, o.ticks);
  EXPECT_DOUBLE_EQ(ledger.dealt[kPlayer], o.damage_dealt[kPlayer]);
  EXPECT_DOUBLE_EQ(ledger.dealt[kOpponent], o.damage_dealt[kOpponent]);
  EXPECT_EQ(ledger.deaths, (o.units[0] - o.alive[0]) + (o.units[1] - o.alive[1]));
}

TEST(Skirmish, ObjectivesAreNormalisedDamage) {
  const SimConfig& c = test::paper_config();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Outcome o = run_skirmish(test::paper_model(random_controller(seed), c.baseline),
                                   find_scenario(c, "random"), seed);
    EXPECT_GE(o.damage_done, 0.0);
    EXPECT_LE(o.damage_done, 1.0);
    EXPECT_GE(o.survival, 0.0);
    EXPECT_LE(o.survival, 1.0);
    EXPECT_DOUBLE_EQ(o.damage_done, o.damage_dealt[kPlayer] / (30 * 160.0));
    EXPECT_DOUBLE_EQ(o.survival, 1 - o.damage_dealt[kOpponent] / (3 * 80.0));
  }
}

TEST(Baseline, ZealotsCloseOnAndDestroyAStaticTarget) {
  const SimConfig& c = test::paper_config();
  SkirmishModel model = test::paper_model(test::zero_controller(), c.baseline);
  model.types.push_back(test::dummy_type(2000));
  const int dummy = static_cast<int>(model.types.size()) - 1;
  const int zealot = find_unit_type(model.types, "FZealot");
  std::vector<UnitPlacement> units = {place(kPlayer, dummy, 5000, 5000, 500)};
  for (int k = 0; k < 5; ++k)
    units.push_back(place(kOpponent, zealot, 6500 + 40 * k, 5200 - 60 * k, 300 + 50 * k));
  Skirmish s(model, units);
  double previous = test::distance(s.state(), 0, 1);
  for (int t = 0; t < 300 && test::distance(s.state(), 0, 1) > 224; ++t) {
    s.step();
    if (t > 15) {  // past turning and accelerating, every tick brings it closer
      const double now = test::distance(s.state(), 0, 1);
      EXPECT_LT(now, previous) << "tick " << t;
      previous = now;
    }
  }
  const Outcome o = s.run();
  EXPECT_EQ(o.winner, kOpponent);
  EXPECT_EQ(o.alive[kPlayer], 0);
  EXPECT_LT(o.ticks, 1200);  // 1500 units at 40/s, then 2000 hp at 5 x 32 per 1.24 s
}

// FastEcslent's target law is the influence-map target's; the baseline's
// nearest-enemy target keeps attracting under it (docs/MODEL.md), where
// c / (d + 1)^e away from the target would send the zealots off.
TEST(Baseline, ClosesOnItsNearestEnemyUnderEitherTargetLaw) {
  const SimConfig& c = test::paper_config();
  for (const TargetLaw law : {TargetLaw::kBounded, TargetLaw::kFastEcslent}) {
    SkirmishModel model = test::paper_model(test::zero_controller(), c.baseline);
    model.world.target_law = law;
    model.types.push_back(test::dummy_type(2000));
    const int dummy = static_cast<int>(model.types.size()) - 1;
    const int zealot = find_unit_type(model.types, "FZealot");
    Skirmish s(model, std::vector<UnitPlacement>{place(kPlayer, dummy, 5000, 5000, 500),
                                                 place(kOpponent, zealot, 6000, 5000, 500)});
    for (int t = 0; t < 100; ++t) s.step();
    EXPECT_LT(test::distance(s.state(), 0, 1), 700) << static_cast<int>(law);
  }
}

TEST(Baseline, IsTheNearestEnemyRule) {
  EXPECT_EQ(test::paper_config().baseline.target, TargetRule::kNearestEnemy);
}

TEST(InfluenceMapTarget, PullsTheSideTowardItsLowestCell) {
  // With I_f = 1 and r = 4 the lowest cells ring the enemy 4 cells out; the
  // player starts far away and must end up near that ring, not on the enemy.
  ControllerParams im = test::zero_controller(TargetRule::kInfluenceMap);
  im.fields[kTarget] = {1000, 0};
  im.im = {4, 1.0, 0.0, 0.0, 1.0};
  SkirmishModel model = test::paper_model(im, test::zero_controller());
  model.types.push_back(test::dummy_type(1e9));
  const int dummy = static_cast<int>(model.types.size()) - 1;
  Skirmish s(model, std::vector<UnitPlacement>{place(kPlayer, 0, 3000, 5050, 550),
                                               place(kOpponent, dummy, 5050, 5050, 550)});
  for (int t = 0; t < 600; ++t) s.step();
  const SkirmishState& st = s.state();
  ASSERT_GE(st.im_target_cell[kPlayer], 0);
  // The ring cell nearest the player: 4 cells toward it from the enemy's cell.
  EXPECT_TRUE(st.im_target[kPlayer].isApprox(Eigen::Vector3d(4650, 5050, 550)));
  EXPECT_LT((Eigen::Vector3d(st.px[0], st.py[0], st.pz[0]) - st.im_target[kPlayer]).norm(), 150.0);
}

// The c_13 that repels a unit from its influence-map target under the gene's
// sign (negative under the bounded law, positive under FastEcslent's c /
// (d + 1)^e away from the target) pulls it in under the paper's "purely
// attractive" field.
TEST(InfluenceMapTarget, TheAttractiveSignPullsWhereTheGenesSignPushes) {
  for (const TargetLaw law : {TargetLaw::kBounded, TargetLaw::kFastEcslent}) {
    for (const TargetSign sign : {TargetSign::kGene, TargetSign::kAttract}) {
      ControllerParams im = test::zero_controller(TargetRule::kInfluenceMap);
      im.fields[kTarget] = {law == TargetLaw::kBounded ? -1000.0 : 1000.0, 0};
      im.im = {4, 1.0, 0.0, 0.0, 1.0};
      SkirmishModel model = test::paper_model(im, test::zero_controller());
      model.world.target_law = law;
      model.world.target_sign = sign;
      model.types.push_back(test::dummy_type(1e9));
      const int dummy = static_cast<int>(model.types.size()) - 1;
      Skirmish s(model, std::vector<UnitPlacement>{place(kPlayer, 0, 3000, 5050, 550),
                                                   place(kOpponent, dummy, 5050, 5050, 550)});
      auto to_target = [&] {
        const SkirmishState& st = s.state();
        return (Eigen::Vector3d(st.px[0], st.py[0], st.pz[0]) - st.im_target[kPlayer]).norm();
      };
      s.step();
      const double start = to_target();
      for (int t = 0; t < 300; ++t) s.step();
      if (sign == TargetSign::kGene) {
        EXPECT_GT(to_target(), start + 500) << static_cast<int>(law);
      } else {
        EXPECT_LT(to_target(), 150) << static_cast<int>(law);
      }
    }
  }
}

// The model lets kiting exist: a hand-written controller keeps vultures near
// the edge of their range and deals far more damage than it takes.
TEST(Kiting, HandWrittenKitersDealClearlyMoreDamageThanTheyTake) {
  const SimConfig& c = test::paper_config();
  const ControllerParams kiting = load_controller(c.dir + "/controllers/kiting.yaml");
  const ScenarioSpec& scenario = find_scenario(c, "clump-vs-clump");
  double kite_dealt = 0, kite_taken = 0, baseline_dealt = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Outcome k = run_skirmish(test::paper_model(kiting, c.baseline), scenario, seed);
    const Outcome b = run_skirmish(test::paper_model(c.baseline, c.baseline), scenario, seed);
    EXPECT_GE(k.damage_dealt[kPlayer], 2 * k.damage_dealt[kOpponent]) << "seed " << seed;
    kite_dealt += k.damage_dealt[kPlayer];
    kite_taken += k.damage_dealt[kOpponent];
    baseline_dealt += b.damage_dealt[kPlayer];
  }
  EXPECT_GE(kite_dealt, 4 * kite_taken);
  EXPECT_GE(kite_dealt, 4 * baseline_dealt);
}

}  // namespace
}  // namespace micro3d
