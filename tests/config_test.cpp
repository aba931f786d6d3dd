// Configuration files: the shipped ones load; every kind of bad input is one
// InputError naming the file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "base/input_error.hpp"
#include "loaders/sim_config.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    static int counter = 0;
    path_ = (fs::temp_directory_path() / ("micro3d_config_test_" + std::to_string(::getpid()) +
                                          "_" + std::to_string(counter++) + ".yaml"))
                .string();
    std::ofstream(path_) << text;
  }
  ~TempFile() { fs::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Runs `load` and returns the error message, failing if nothing was thrown.
template <typename F>
std::string error_of(F load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

const char* kGoodUnits = R"(units:
  FVulture:
    hp: 80
    max_speed: 64
    acceleration: 64
    turn_rate: 180
    climb_rate: 20
    damage: 20
    hits: 1
    range: 256
    cooldown: 1.1
)";

TEST(Config, ShippedConfigsLoad) {
  const SimConfig& c = test::default_config();
  EXPECT_EQ(c.world.motion.vertical_law, MotionRules::VerticalLaw::kAltitudeTarget);
  EXPECT_EQ(test::paper_config().world.motion.vertical_law, MotionRules::VerticalLaw::kHeading);
  EXPECT_EQ(c.world.dt, 0.1);
  EXPECT_EQ(c.world.tick_limit, 3000);
  EXPECT_EQ(c.world.max.z(), 1000.0);
  ASSERT_EQ(c.units.size(), 2u);
  const UnitType& v = c.units[find_unit_type(c.units, "FVulture")];
  const UnitType& z = c.units[find_unit_type(c.units, "FZealot")];
  EXPECT_EQ(v.max_hp, 80);
  EXPECT_EQ(v.max_speed, 64);
  EXPECT_EQ(v.damage_per_hit * v.hits_per_attack, 20);
  EXPECT_EQ(v.weapon_range, 160);  // Table I's 256 is the sight (docs/MODEL.md)
  EXPECT_EQ(v.weapon_cooldown, 1.1);
  EXPECT_EQ(z.max_hp, 160);
  EXPECT_EQ(z.max_speed, 40);
  EXPECT_EQ(z.damage_per_hit, 16);
  EXPECT_EQ(z.hits_per_attack, 2);
  EXPECT_EQ(z.weapon_range, 15);  // melee
  EXPECT_EQ(z.weapon_cooldown, 1.24);
  // The paper's r_c = 2: units per second toward the altitude aim in the
  // default (FastEcslent's climbrate x dtime), per tick in the paper-words
  // profile's 3D-heading reading.
  EXPECT_EQ(v.climb_rate, 2.0);
  EXPECT_EQ(test::paper_config().units[0].climb_rate * c.world.dt, 2.0);
  EXPECT_GE(c.scenarios.size(), 4u);
  load_controller(c.dir + "/controllers/kiting.yaml");
}

const char* kGoodWorld = R"(world:
  min: [0, 0, 0]
  max: [10000, 10000, 1000]
  dt: 0.1
  tick_limit: 3000
influence_map:
  cell_size: 100
  rebuild_interval: 10
  ownership: enemy-map
weapons:
  cooldown_clock: engaged
  start: loaded
  on_fire: stop
  targeting: nearest
motion:
  speed_law: desired-speed
  speed_regain: 1
  turn_law: rate
  vertical_law: heading
  altitude_gain: 10
fields:
  target_law: bounded
)";

TEST(Config, WorldWeaponRules) {
  const WorldSpec w = parse_world("w.yaml", kGoodWorld);
  EXPECT_EQ(w.weapons.cooldown_clock, WeaponRules::CooldownClock::kWhileEngaged);
  EXPECT_TRUE(w.weapons.start_loaded);
  EXPECT_TRUE(w.weapons.stop_to_fire);
  std::string always = kGoodWorld;
  always.replace(always.find("engaged"), 7, "always");
  always.replace(always.find("loaded"), 6, "ready");
  always.replace(always.find("stop"), 4, "keep-moving");
  const WorldSpec a = parse_world("w.yaml", always);
  EXPECT_EQ(a.weapons.cooldown_clock, WeaponRules::CooldownClock::kAlways);
  EXPECT_FALSE(a.weapons.start_loaded);
  EXPECT_FALSE(a.weapons.stop_to_fire);

  std::string typo = kGoodWorld;
  typo.replace(typo.find("engaged"), 7, "engagd");
  const std::string e = error_of([&] { parse_world("w.yaml", typo); });
  expect_contains(e, "w.yaml:11:");
  expect_contains(e, "weapons.cooldown_clock");
  expect_contains(e, "always");
  // The rules are a reading of the paper: no silent default when missing.
  std::string missing = kGoodWorld;
  missing.erase(missing.find("  start: loaded\n"));
  expect_contains(error_of([&] { parse_world("w.yaml", missing); }),
                  "weapons: missing key 'start'");
}

// Each of FastEcslent's laws is a named choice; no silent default.
TEST(Config, WorldMechanicsChoices) {
  const WorldSpec paper = parse_world("w.yaml", kGoodWorld);
  EXPECT_TRUE(paper.motion.is_paper_default());
  EXPECT_EQ(paper.weapons.targeting, WeaponRules::Targeting::kNearest);
  EXPECT_EQ(paper.im_ownership, InfluenceOwnership::kEnemyMap);
  EXPECT_EQ(paper.target_law, TargetLaw::kBounded);
  std::string fe = kGoodWorld;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"desired-speed", "top-speed"},
           {"speed_regain: 1", "speed_regain: 3"},
           {"turn_law: rate", "turn_law: slerp"},
           {"vertical_law: heading", "vertical_law: altitude-target"},
           {"targeting: nearest", "targeting: closest-ever"},
           {"ownership: enemy-map", "ownership: own-map"},
           {"target_law: bounded", "target_law: fastecslent"}})
    fe.replace(fe.find(from), from.size(), to);
  const WorldSpec w = parse_world("w.yaml", fe);
  EXPECT_EQ(w.motion.speed_law, MotionRules::SpeedLaw::kTopSpeed);
  EXPECT_EQ(w.motion.speed_regain, 3.0);
  EXPECT_EQ(w.motion.turn_law, MotionRules::TurnLaw::kSlerp);
  EXPECT_EQ(w.motion.vertical_law, MotionRules::VerticalLaw::kAltitudeTarget);
  EXPECT_EQ(w.motion.altitude_gain, 10.0);
  EXPECT_EQ(w.weapons.targeting, WeaponRules::Targeting::kClosestEver);
  EXPECT_EQ(w.im_ownership, InfluenceOwnership::kOwnMap);
  EXPECT_EQ(w.target_law, TargetLaw::kFastEcslent);
  std::string missing = kGoodWorld;
  missing.erase(missing.find("  turn_law: rate\n"), 17);
  expect_contains(error_of([&] { parse_world("w.yaml", missing); }),
                  "motion: missing key 'turn_law'");
}

// The target field's sign is optional (files before it read as the gene's)
// and, when given, one of its two names.
TEST(Config, TargetSignIsOptionalAndNamed) {
  EXPECT_EQ(parse_world("w.yaml", kGoodWorld).target_sign, TargetSign::kGene);
  std::string attract = kGoodWorld;
  const std::string law = "target_law: bounded\n";
  attract.insert(attract.find(law) + law.size(), "  target_sign: attract\n");
  EXPECT_EQ(parse_world("w.yaml", attract).target_sign, TargetSign::kAttract);
  std::string bad = attract;
  bad.replace(bad.find("attract"), 7, "repel");
  expect_contains(error_of([&] { parse_world("w.yaml", bad); }), "target_sign");
  EXPECT_EQ(test::default_config().world.target_sign, TargetSign::kGene);
}

// configs/fastecslent/ loads and differs from configs/ exactly in the
// mechanics it names (docs/MODEL.md, "Profiles").
TEST(Config, FastEcslentProfileLoads) {
  const SimConfig fe = load_sim_config(std::string(MICRO3D_TEST_CONFIG_DIR) + "/fastecslent");
  EXPECT_EQ(fe.world.motion.speed_law, MotionRules::SpeedLaw::kTopSpeed);
  EXPECT_EQ(fe.world.weapons.targeting, WeaponRules::Targeting::kClosestEver);
  EXPECT_EQ(fe.world.im_ownership, InfluenceOwnership::kOwnMap);
  EXPECT_EQ(fe.baseline.target, TargetRule::kInfluenceMap);
  EXPECT_EQ(fe.baseline.fields[kEnemyDistanceAttract].e, -0.5);  // 8000 / x^0.5
  EXPECT_EQ(fe.units.size(), test::paper_config().units.size());
}

// configs/fastecslent-engine/ loads with the engine's numbers, and both
// FastEcslent profiles select its choices of docs/MODEL.md.
TEST(Config, FastEcslentEngineProfileLoads) {
  const std::string dir = MICRO3D_TEST_CONFIG_DIR;
  for (const char* profile : {"/fastecslent", "/fastecslent-engine"}) {
    const SimConfig fe = load_sim_config(dir + profile);
    EXPECT_EQ(fe.world.weapons.cooldown_reset, WeaponRules::CooldownReset::kRestart);
    EXPECT_EQ(fe.world.im_first_rebuild, FirstRebuild::kAfterInterval);
    EXPECT_EQ(fe.world.im_tie_break, TieBreak::kEntityOrder);
    EXPECT_EQ(fe.world.motion.altitude_clamp, MotionRules::AltitudeClamp::kNone);
    EXPECT_EQ(fe.world.motion.altitude_aim_floor, 2.0);
    EXPECT_EQ(fe.world.motion.arrival, MotionRules::Arrival::kCoast);
    EXPECT_EQ(fe.world.chromosome_decoder, ChromosomeDecoder::kFastEcslent);
  }
  const SimConfig engine = load_sim_config(dir + "/fastecslent-engine");
  const UnitType& zealot = engine.units[find_unit_type(engine.units, "FZealot")];
  EXPECT_EQ(zealot.armor, 1.0);
  EXPECT_EQ(zealot.max_hp, 100.0);
  EXPECT_EQ(zealot.damage_per_hit, 9.0);
  EXPECT_EQ(engine.scenarios[0].groups[1].count, 25);
  EXPECT_EQ(engine.scenarios[0].groups[0].shape, Shape::kCube);
  EXPECT_EQ(engine.scenarios[1].groups[1].shape, Shape::kSpread);
}

// The shipped default is the paper-words profile with FastEcslent's vertical
// physics and nothing else (docs/MODEL.md, "Profiles").
TEST(Config, TheDefaultChangesOnlyTheVerticalPhysicsOfThePapersWords) {
  const SimConfig& paper = test::paper_config();
  const SimConfig& f = test::default_config();
  EXPECT_EQ(f.world.motion.vertical_law, MotionRules::VerticalLaw::kAltitudeTarget);
  EXPECT_EQ(f.world.motion.altitude_gain, 10.0);
  EXPECT_EQ(f.world.motion.altitude_aim_floor, 2.0);
  EXPECT_EQ(f.world.motion.altitude_clamp, MotionRules::AltitudeClamp::kNone);
  for (const UnitType& t : f.units) EXPECT_EQ(t.climb_rate, 2.0) << t.name;
  EXPECT_EQ(f.scenarios_text, paper.scenarios_text);
  EXPECT_EQ(f.baseline_text, paper.baseline_text);
  WorldSpec w = f.world;
  w.motion.vertical_law = paper.world.motion.vertical_law;
  w.motion.altitude_aim_floor = paper.world.motion.altitude_aim_floor;
  w.motion.altitude_clamp = paper.world.motion.altitude_clamp;
  EXPECT_TRUE(w.motion.is_paper_default());
  EXPECT_EQ(w.weapons.targeting, paper.world.weapons.targeting);
  EXPECT_EQ(w.im_ownership, paper.world.im_ownership);
  EXPECT_EQ(w.target_law, paper.world.target_law);
  EXPECT_EQ(w.chromosome_decoder, paper.world.chromosome_decoder);
  EXPECT_EQ(w.tick_limit, paper.world.tick_limit);
}

// Files written before the findings' keys existed (replays embed them) read
// with the earlier behaviour.
TEST(Config, FindingsKeysAreOptional) {
  const SimConfig c = test::paper_config();
  std::string text = c.world_text;
  for (const char* key :
       {"  first_rebuild:", "  initial_target:", "  tie_break:", "  cooldown_reset:",
        "  altitude_aim_floor:", "  altitude_clamp:", "  arrival:", "  arrival_radius:"}) {
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    text.erase(at, text.find('\n', at) + 1 - at);
  }
  const std::size_t chromosome = text.find("\nchromosome:");
  ASSERT_NE(chromosome, std::string::npos);
  text.erase(chromosome + 1);
  const WorldSpec old = parse_world("old.yaml", text);
  EXPECT_EQ(old.weapons.cooldown_reset, WeaponRules::CooldownReset::kCarry);
  EXPECT_EQ(old.im_first_rebuild, FirstRebuild::kStart);
  EXPECT_EQ(old.im_tie_break, TieBreak::kCentroid);
  EXPECT_EQ(old.motion.altitude_clamp, MotionRules::AltitudeClamp::kBox);
  EXPECT_EQ(old.motion.altitude_aim_floor, old.min.z());
  EXPECT_EQ(old.motion.arrival, MotionRules::Arrival::kNone);
  EXPECT_EQ(old.chromosome_decoder, ChromosomeDecoder::kPaper);
  EXPECT_EQ(test::paper_config().units[0].armor, 0.0);
  // after-interval needs its point, coast its radius.
  std::string bad = c.world_text;
  bad.replace(bad.find("first_rebuild: start"), 20, "first_rebuild: after-interval");
  bad.erase(bad.find("  initial_target:"),
            bad.find('\n', bad.find("  initial_target:")) + 1 - bad.find("  initial_target:"));
  EXPECT_THROW(parse_world("bad.yaml", bad), InputError);
}

TEST(Config, MissingFile) {
  expect_contains(error_of([] { load_units("/nonexistent/units.yaml"); }),
                  "/nonexistent/units.yaml: cannot open file");
}

TEST(Config, SyntaxErrorNamesTheLine) {
  TempFile f("units:\n  FVulture: {hp: 80\n  FZealot: [\n");
  const std::string e = error_of([&] { load_units(f.path()); });
  expect_contains(e, f.path() + ":");
  expect_contains(e, "YAML syntax error");
}

TEST(Config, UnknownKeyIsATypoNotIgnored) {
  std::string text = kGoodUnits;
  text.replace(text.find("max_speed"), 9, "max_sped");
  TempFile f(text);
  const std::string e = error_of([&] { load_units(f.path()); });
  expect_contains(e, f.path() + ":");
  expect_contains(e, "units.FVulture");
  expect_contains(e, f.path() + ":4:");
  expect_contains(e, "units.FVulture.max_sped: unknown key (did you mean 'max_speed'?)");
}

TEST(Config, ExtraKeyIsRejectedWithItsLine) {
  std::string text = kGoodUnits;
  text += "    shields: 1\n";  // FastEcslent's, not modelled
  TempFile f(text);
  const std::string e = error_of([&] { load_units(f.path()); });
  expect_contains(e, f.path() + ":12:");
  expect_contains(e, "units.FVulture.shields: unknown key");
}

TEST(Config, ValueOutOfRange) {
  std::string text = kGoodUnits;
  text.replace(text.find("hp: 80"), 6, "hp: -5");
  TempFile f(text);
  const std::string e = error_of([&] { load_units(f.path()); });
  expect_contains(e, f.path() + ":3:");
  expect_contains(e, "units.FVulture.hp: must be in");
}

TEST(Config, WrongType) {
  std::string text = kGoodUnits;
  text.replace(text.find("hits: 1"), 7, "hits: 1.5");
  TempFile f(text);
  expect_contains(error_of([&] { load_units(f.path()); }),
                  "units.FVulture.hits: expected an integer");
  TempFile g(
      "world: {min: [0, 0], max: [1, 1, 1], dt: 0.1, tick_limit: 5}\n"
      "influence_map: {cell_size: 1, rebuild_interval: 1}\n");
  expect_contains(error_of([&] { load_world(g.path()); }), "world.min: expected [x, y, z]");
}

TEST(Config, DuplicateKey) {
  TempFile f(
      "world: {min: [0, 0, 0], max: [1, 1, 1], dt: 0.1, dt: 0.2, tick_limit: 5}\n"
      "influence_map: {cell_size: 1, rebuild_interval: 1}\n");
  expect_contains(error_of([&] { load_world(f.path()); }), "world.dt: duplicate key");
}

TEST(Config, ScenarioWithUnknownUnitType) {
  TempFile f(
      "scenarios:\n  s:\n    groups:\n"
      "      - {side: player, type: FVulture, count: 3, shape: clump, center: [1, 1, 1], radius: "
      "4}\n"
      "      - {side: opponent, type: Zealot, count: 3, shape: clump, center: [1, 1, 1], radius: "
      "4}\n");
  const std::string e = error_of([&] { load_scenarios(f.path(), test::paper_config().units); });
  expect_contains(e, f.path() + ":5:");
  expect_contains(e, "scenarios.s.groups[1].type: unknown unit type 'Zealot'");
}

TEST(Config, ScenarioNeedsBothSidesAndAKnownShape) {
  TempFile f(
      "scenarios:\n  s:\n    groups:\n"
      "      - {side: player, type: FVulture, count: 3, shape: clump, center: [1, 1, 1], radius: "
      "4}\n");
  expect_contains(error_of([&] { load_scenarios(f.path(), test::paper_config().units); }),
                  "needs units on both sides");
  TempFile g(
      "scenarios:\n  s:\n    groups:\n"
      "      - {side: player, type: FVulture, count: 3, shape: blob, center: [1, 1, 1], radius: "
      "4}\n");
  expect_contains(error_of([&] { load_scenarios(g.path(), test::paper_config().units); }),
                  "shape: 'blob' is not one of: clump, cloud");
  TempFile h(
      "scenarios:\n  s:\n    groups:\n"
      "      - {side: player, type: FVulture, count: 3, shape: cloud, center: [1, 1, 1], radius: "
      "4}\n");
  expect_contains(error_of([&] { load_scenarios(h.path(), test::paper_config().units); }),
                  "missing key 'thickness'");
}

TEST(Config, ControllerErrors) {
  TempFile f("target: nearest\nfields: {}\ninfluence_map: {}\n");
  expect_contains(error_of([&] { load_controller(f.path()); }),
                  "target: 'nearest' is not one of: influence-map, nearest-enemy");
  TempFile g("target: nearest-enemy\nfields: {target: {c: 1, e: 0}}\ninfluence_map: {}\n");
  expect_contains(error_of([&] { load_controller(g.path()); }),
                  "missing key 'friend_distance_attract'");
  TempFile h("chromosome: \"0101\"\n");
  const std::string e = error_of([&] { load_controller(h.path()); });
  expect_contains(e, h.path() + ":1:");
  expect_contains(e, "expected 226 characters");
  std::string big = "target: nearest-enemy\nfields:\n";
  for (auto name : kFieldNames) big += "  " + std::string(name) + ": {c: 0, e: 0}\n";
  big += "influence_map: {radius: 9, falloff: 0, w_health: 0, w_cooldown: 0, w_const: 0}\n";
  TempFile k(big);
  expect_contains(error_of([&] { load_controller(k.path()); }),
                  "influence_map.radius: must be in [0, 8], got 9");
}

TEST(Config, ChromosomeParameterFile) {
  TempFile f("chromosome: \"" + std::string(226, '1') + "\"\n");
  const ControllerParams p = load_controller(f.path());
  EXPECT_EQ(p.fields[kTarget].c, 10000.0);
  EXPECT_EQ(p.target, TargetRule::kInfluenceMap);
}

TEST(Config, UnknownScenarioListsTheKnownOnes) {
  const std::string e = error_of([] { find_scenario(test::paper_config(), "clump"); });
  expect_contains(e, "unknown scenario 'clump'");
  expect_contains(e, "clump-vs-clump");
}

}  // namespace
}  // namespace micro3d
