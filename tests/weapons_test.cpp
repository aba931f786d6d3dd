// Weapons: range, nearest target, cooldown period, the damage cap, the
// zealot's two hits, simultaneous fire, and the two cooldown rules (the
// clock, the loaded start) of configs/world.yaml.
#include <gtest/gtest.h>

#include <vector>

#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using test::place;

// A recorder of shots and deaths, tick by tick.
struct Events : SkirmishObserver {
  std::vector<ShotEvent> shots;
  std::vector<DeathEvent> deaths;
  void on_tick(const SkirmishModel&, const SkirmishState& s) override {
    shots.insert(shots.end(), s.shots.begin(), s.shots.end());
    deaths.insert(deaths.end(), s.deaths.begin(), s.deaths.end());
  }
};

// Units that stand still (zero controllers) next to dummies.
struct Range {
  SkirmishModel model = test::paper_model(test::zero_controller(), test::zero_controller());
  int vulture = find_unit_type(model.types, "FVulture");
  int zealot = find_unit_type(model.types, "FZealot");
  int dummy;
  Range(double dummy_hp = 1e9) {
    // StarCraft's rules, whatever the shipped world.yaml says: the tests
    // below that want the other rules set them.
    model.world.weapons.cooldown_clock = WeaponRules::CooldownClock::kAlways;
    model.world.weapons.start_loaded = false;
    model.world.weapons.stop_to_fire = false;
    // The distances below are chosen for reaches of 256 and 224, whatever
    // configs/units.yaml says (its defaults are 160 and 15: docs/MODEL.md).
    model.types[vulture].weapon_range = 256;
    model.types[zealot].weapon_range = 224;
    model.types.push_back(test::dummy_type(dummy_hp));
    dummy = static_cast<int>(model.types.size()) - 1;
  }
  Events run(const std::vector<UnitPlacement>& units, int ticks) {
    model.world.tick_limit = ticks;
    Skirmish skirmish(model, units);
    Events e;
    skirmish.run(&e);
    return e;
  }
};

TEST(Weapons, FiresInsideRangeOnly) {
  Range r;
  Events in = r.run(
      {place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5255.9, 5000, 500)},
      1);
  ASSERT_EQ(in.shots.size(), 1u);
  EXPECT_EQ(in.shots[0].damage, 20.0);
  Events out = r.run(
      {place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5256.1, 5000, 500)},
      20);
  EXPECT_TRUE(out.shots.empty());
}

TEST(Weapons, RangeIsThreeDimensional) {
  Range r;
  // 200 across and 160 up: 256.1 apart.
  Events e = r.run(
      {place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5200, 5000, 660.1)},
      5);
  EXPECT_TRUE(e.shots.empty());
}

TEST(Weapons, TargetsTheNearestLivingEnemyInAnyDirection) {
  Range r;
  Events e =
      r.run({place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5200, 5000, 500),
             place(kOpponent, r.dummy, 4850, 5000, 500),  // behind, nearer
             place(kOpponent, r.dummy, 5000, 5220, 500)},
            1);
  ASSERT_EQ(e.shots.size(), 1u);
  EXPECT_EQ(e.shots[0].target, 2);
}

TEST(Weapons, VultureCooldownIsElevenTicks) {
  Range r;
  Events e = r.run(
      {place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5100, 5000, 500)},
      100);
  ASSERT_GE(e.shots.size(), 9u);
  for (std::size_t k = 0; k < e.shots.size(); ++k) EXPECT_EQ(e.shots[k].tick, 11 * k);
}

TEST(Weapons, ZealotCooldownAveragesOnePointTwoFourSeconds) {
  Range r;
  Events e =
      r.run({place(kPlayer, r.dummy, 5000, 5000, 500), place(kOpponent, r.zealot, 5100, 5000, 500)},
            1300);
  std::vector<int> ticks;
  for (const auto& s : e.shots)
    if (s.shooter == 1) ticks.push_back(s.tick);
  ASSERT_GE(ticks.size(), 100u);
  // 100 attacks take 99 periods of 12.4 ticks on average (each 12 or 13).
  EXPECT_NEAR(ticks[99] - ticks[0], 99 * 12.4, 1.0);
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    EXPECT_GE(ticks[k] - ticks[k - 1], 12);
    EXPECT_LE(ticks[k] - ticks[k - 1], 13);
  }
}

TEST(Weapons, ZealotDeliversTwoHitsOfSixteen) {
  Range r;
  Events e = r.run(
      {place(kPlayer, r.dummy, 5000, 5000, 500), place(kOpponent, r.zealot, 5100, 5000, 500)}, 1);
  ASSERT_EQ(e.shots.size(), 1u);
  EXPECT_EQ(e.shots[0].damage, 32.0);
}

TEST(Weapons, DamageCountsOnlyUpToRemainingHitPoints) {
  Range r(20);  // dummies with 20 hp
  Events e = r.run(
      {place(kPlayer, r.dummy, 5000, 5000, 500), place(kOpponent, r.zealot, 5100, 5000, 500)}, 3);
  ASSERT_EQ(e.shots.size(), 1u);
  EXPECT_EQ(e.shots[0].damage, 20.0);  // 16 + 4, not 32
  ASSERT_EQ(e.deaths.size(), 1u);
  EXPECT_EQ(e.deaths[0].unit, 0);
  Range r2(10);
  SkirmishModel& m = r2.model;
  m.world.tick_limit = 5;
  Skirmish s(m, std::vector<UnitPlacement>{place(kPlayer, r2.vulture, 5000, 5000, 500),
                                           place(kOpponent, r2.dummy, 5100, 5000, 500)});
  const Outcome o = s.run();
  EXPECT_EQ(o.damage_dealt[kPlayer], 10.0);
  EXPECT_EQ(o.damage_done, 1.0);
  EXPECT_EQ(o.winner, kPlayer);
}

TEST(Weapons, SimultaneousShotsShareTheCap) {
  Range r(30);
  // Two vultures fire at one 30 hp dummy on the same tick: 20 + 10.
  Events e =
      r.run({place(kPlayer, r.vulture, 5000, 5000, 500), place(kPlayer, r.vulture, 5000, 5010, 500),
             place(kOpponent, r.dummy, 5100, 5000, 500)},
            3);
  ASSERT_EQ(e.shots.size(), 2u);
  EXPECT_EQ(e.shots[0].damage + e.shots[1].damage, 30.0);
  EXPECT_EQ(e.shots[0].damage, 20.0);
  EXPECT_EQ(e.deaths.size(), 1u);
}

TEST(Weapons, AUnitKilledThisTickStillFires) {
  Range r;
  r.model.types[r.vulture].max_hp = 20;  // one zealot hit... two hits kill it
  Events e = r.run(
      {place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.zealot, 5100, 5000, 500)}, 3);
  ASSERT_EQ(e.shots.size(), 2u);
  EXPECT_EQ(e.shots[0].shooter, 0);
  EXPECT_EQ(e.shots[1].shooter, 1);
  EXPECT_EQ(e.deaths.size(), 1u);
}

TEST(Weapons, DeadUnitsAreNotTargets) {
  Range r(20);
  // The near dummy dies on tick 0; later shots go to the far one.
  Events e =
      r.run({place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5100, 5000, 500),
             place(kOpponent, r.dummy, 5200, 5000, 500)},
            30);
  ASSERT_GE(e.shots.size(), 2u);
  EXPECT_EQ(e.shots[0].target, 1);
  for (std::size_t k = 1; k < e.shots.size(); ++k) EXPECT_EQ(e.shots[k].target, 2);
}

TEST(Weapons, LoadedWeaponsFireOneCooldownAfterTheStart) {
  Range r;
  r.model.world.weapons.start_loaded = true;
  Events e = r.run(
      {place(kPlayer, r.vulture, 5000, 5000, 500), place(kOpponent, r.dummy, 5100, 5000, 500)}, 40);
  // As if each weapon had fired on the tick before the first: 10, 21, 32.
  ASSERT_EQ(e.shots.size(), 3u);
  for (std::size_t k = 0; k < e.shots.size(); ++k) EXPECT_EQ(e.shots[k].tick, 10 + 11 * k);
}

// Drives fire_weapons by hand for one vulture and one dummy whose distance
// the test chooses tick by tick: in range on ticks [0, 3) and from tick 21.
struct HandDriven {
  std::vector<WeaponSpec> weapons;
  SkirmishState s;
  HandDriven() {
    const SkirmishModel model = test::paper_model(test::zero_controller(), test::zero_controller());
    const UnitType& vulture = model.types[find_unit_type(model.types, "FVulture")];
    weapons = {{vulture.weapon_range * vulture.weapon_range, vulture.weapon_cooldown,
                vulture.damage_per_hit, vulture.hits_per_attack},
               {0, 1, 0, 0}};
    s.unit_count = 2;
    s.hp = {80, 1e9};
    s.cooldown = {0, 1e9};
    s.speed = {50, 0};
    s.alive = {1, 1};
    s.side = {kPlayer, kOpponent};
    s.alive_count = {1, 1};
  }
  // One tick with the dummy at distance d.
  void tick(double d, const WeaponRules& rules) {
    s.shots.clear();
    fire_weapons(s, weapons, {1, -1}, {d * d, 0}, 0.1, rules);
    s.tick += 1;
  }
};

std::vector<int> shot_ticks(WeaponRules::CooldownClock clock) {
  HandDriven h;
  WeaponRules rules;
  rules.cooldown_clock = clock;
  std::vector<int> ticks;
  while (h.s.tick < 40) {
    h.tick(h.s.tick < 3 || h.s.tick >= 21 ? 100 : 1000, rules);
    for (const ShotEvent& shot : h.s.shots) ticks.push_back(shot.tick);
  }
  return ticks;
}

TEST(Weapons, StopToFireLeavesTheShooterAtSpeedZero) {
  WeaponRules rules;
  HandDriven keep;
  keep.tick(100, rules);
  ASSERT_EQ(keep.s.shots.size(), 1u);
  EXPECT_EQ(keep.s.speed[0], 50);
  rules.stop_to_fire = true;
  HandDriven stop;
  stop.tick(1000, rules);  // no shot, no stop
  EXPECT_EQ(stop.s.speed[0], 50);
  stop.tick(100, rules);
  ASSERT_EQ(stop.s.shots.size(), 1u);
  EXPECT_EQ(stop.s.speed[0], 0);
}

TEST(Weapons, CooldownAlwaysElapsesWhileOutOfRange) {
  // Ready again at tick 11, out of range until 21: fires at once, then 32.
  EXPECT_EQ(shot_ticks(WeaponRules::CooldownClock::kAlways), (std::vector<int>{0, 21, 32}));
}

TEST(Weapons, EngagedCooldownElapsesOnlyInRange) {
  // Two in-range ticks (1, 2) after the shot, then nine more from tick 21:
  // the second shot is at 29; the third would be at 40, after the last tick.
  EXPECT_EQ(shot_ticks(WeaponRules::CooldownClock::kWhileEngaged), (std::vector<int>{0, 29}));
}

TEST(Weapons, ArmourIsTakenOffEachHit) {
  Range r;
  r.model.types[r.zealot].max_hp = 1e9;
  auto first_hit = [&](double armor) {
    r.model.types[r.zealot].armor = armor;
    Events e = r.run({place(kPlayer, r.vulture, 5000, 5000, 500),
                      place(kOpponent, r.zealot, 5240, 5000, 500)},  // beyond the zealot's 224
                     1);
    EXPECT_EQ(e.shots.size(), 1u);
    return e.shots.empty() ? -1.0 : e.shots[0].damage;
  };
  EXPECT_EQ(first_hit(0), 20.0);
  EXPECT_EQ(first_hit(1), 19.0);  // FastEcslent's zealot: armor 1
  EXPECT_EQ(first_hit(25), 0.0);  // never below 0
}

TEST(Weapons, RestartGivesAWholeNumberOfTicksCarryTheMeanCooldown) {
  // The zealot's 1.24 s at dt 0.1: carry alternates 12 and 13 ticks (12.4 on
  // average); restart sets the full 1.24 after each attack, so the timer is
  // ready on the 13th tick, every time (FastEcslent's strict cooldownTimer <
  // 0 gives 13 too: 1.24 - 12 x 0.1 = 0.04 is not below 0).
  auto periods = [](WeaponRules::CooldownReset reset) {
    Range r;
    r.model.world.weapons.cooldown_reset = reset;
    Events e = r.run(
        {place(kPlayer, r.dummy, 5000, 5000, 500), place(kOpponent, r.zealot, 5100, 5000, 500)},
        1300);
    std::vector<int> p;
    int last = -1;
    for (const auto& s : e.shots) {
      if (s.shooter != 1) continue;
      if (last >= 0) p.push_back(s.tick - last);
      last = s.tick;
    }
    return p;
  };
  const std::vector<int> restart = periods(WeaponRules::CooldownReset::kRestart);
  ASSERT_GE(restart.size(), 90u);
  for (const int p : restart) EXPECT_EQ(p, 13);
  const std::vector<int> carry = periods(WeaponRules::CooldownReset::kCarry);
  ASSERT_GE(carry.size(), 99u);
  int sum = 0;
  for (std::size_t k = 0; k < 99; ++k) sum += carry[k];
  EXPECT_NEAR(sum, 99 * 12.4, 1.0);
}

}  // namespace
}  // namespace micro3d
