// simulate --record, record, replay info/verify/export as a user runs them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "replays/member_replay.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"

namespace {

using namespace micro3d::test;
namespace fs = std::filesystem;

const std::string kKiting = MICRO3D_TEST_CONFIG_DIR "/controllers/kiting.yaml";
const std::string kQuick = MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml";

std::string record_one(const std::string& name, int ticks) {
  const std::string path = temp_path(name);
  const CommandResult r = run("simulate --scenario vulture-cloud --seed 4 --params " + kKiting +
                              " --ticks " + std::to_string(ticks) + " --record " + path);
  EXPECT_EQ(r.code, 0) << r.err;
  return path;
}

TEST(ReplayCli, InfoShowsMetadataOutcomeAndBehaviour) {
  const std::string path = record_one("info.m3r", 400);
  const CommandResult text = run("replay info " + path);
  ASSERT_EQ(text.code, 0) << text.err;
  for (const char* part : {"vulture-cloud, seed 4", "3 FVulture", "30 FZealot", "controller params",
                           "behaviour", "damage done", "bytes per unit-tick"})
    EXPECT_NE(text.out.find(part), std::string::npos) << part << "\n" << text.out;
  const CommandResult json = run("replay info --json " + path);
  ASSERT_EQ(json.code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["scenario"], "vulture-cloud");
  EXPECT_EQ(j["sides"][0]["units"], 3);
  EXPECT_EQ(j["sides"][1]["controller"], "baseline");
  EXPECT_EQ(j["frames"].get<int>(), j["outcome"]["ticks"].get<int>() + 1);
  EXPECT_TRUE(j["sides"][0]["behaviour"]["label"].is_string());
  // The same outcome as simulate reports.
  const auto sim = nlohmann::json::parse(
      run("simulate --scenario vulture-cloud --seed 4 --ticks 400 --json --params " + kKiting).out);
  EXPECT_EQ(j["outcome"]["damage_done"], sim["damage_done"]);
  EXPECT_EQ(j["outcome"]["ticks"], sim["ticks"]);
  fs::remove(path);
}

// Both sides 3 FVulture + 10 FZealot, built with the replay writer (not
// simulated): the player's vultures kite three of the opponent's zealots
// (240 ahead of them, backing off as fast as they chase, firing every 1.1 s)
// while the player's zealots run from the enemy 20000 away without firing;
// the opponent's other units stand 30000 away. `mixed` false leaves out the
// player's zealots.
micro3d::replay::Replay kiters_and_runners(bool mixed = true) {
  using namespace micro3d::replay;
  Replay r;
  r.meta.program = "test";
  r.meta.scenario = "mixed-test";
  r.meta.seed = 3;
  r.meta.dt = 0.1;
  r.meta.tick_limit = 1000;
  r.meta.world_min = {-40000, -1000, 0};
  r.meta.world_max = {10000, 30000, 1000};
  r.meta.types = {{"FVulture", 80, 64, 256, 1.1, 20}, {"FZealot", 160, 40, 224, 1.24, 32}};
  r.meta.sides[0] = {"player", "params", "", ""};
  r.meta.sides[1] = {"opponent", "baseline", "", ""};
  struct Placed {
    int type, side;
    double x, y, vx, vy;
  };
  std::vector<Placed> units;
  for (int k = 0; k < 3; ++k) units.push_back({0, 0, 240, 2000.0 * k, 40, 0});
  if (mixed)
    for (int k = 0; k < 10; ++k) units.push_back({1, 0, 0, 20000 + 100.0 * k, 0, 40});
  const int chased = static_cast<int>(units.size());
  for (int k = 0; k < 3; ++k) units.push_back({0, 1, -30000, 10000 + 200.0 * k, 0, 0});
  for (int k = 0; k < 10; ++k)
    units.push_back(k < 3 ? Placed{1, 1, 0, 2000.0 * k, 40, 0}
                          : Placed{1, 1, -30000, 2000.0 * k, 0, 0});
  for (const Placed& u : units) r.meta.units.push_back({u.type, u.side});
  const int n = static_cast<int>(units.size());
  for (int t = 0; t <= 200; ++t) {
    Frame f;
    f.tick = t;
    f.resize(n);
    for (int i = 0; i < n; ++i) {
      const Placed& u = units[i];
      f.px[i] = u.x + u.vx * t * 0.1, f.py[i] = u.y + u.vy * t * 0.1, f.pz[i] = 500;
      f.vx[i] = u.vx, f.vy[i] = u.vy;
      f.hx[i] = 1;
      f.hp[i] = u.type == 0 ? 80 : 160;
      f.alive[i] = 1;
    }
    r.frames.push_back(f);
  }
  // The three chasing zealots are the opponent's units 3 to 5.
  for (int t = 1; t <= 200; t += 11)
    for (int k = 0; k < 3; ++k) r.shots.push_back({t, k, chased + 3 + k, 20});
  r.summary.ticks = 200;
  r.summary.alive = {n - 13, 13};
  r.summary.damage_dealt = {20.0 * r.shots.size(), 0};
  r.summary.total_hp = {3 * 80.0 + (mixed ? 1600 : 0), 3 * 80.0 + 1600};
  return r;
}

TEST(ReplayCli, InfoLabelsEachTypeOfAMixedSide) {
  const std::string path = temp_path("mixed-info.m3r");
  micro3d::replay::save_replay(path, kiters_and_runners());
  const CommandResult text = run("replay info " + path);
  ASSERT_EQ(text.code, 0) << text.err;
  const std::string& out = text.out;
  EXPECT_NE(
      out.find("player    3 FVulture + 10 FZealot, controller params (parameter file): alive 13"),
      std::string::npos)
      << out;
  // Each type's count, outcome and behaviour, after its side's line.
  const std::size_t vultures = out.find("3 FVulture: alive 3, damage dealt 1140.0, 57 shots");
  const std::size_t zealots = out.find("10 FZealot: alive 10, damage dealt 0.0, 0 shots");
  const std::size_t opponent = out.find("opponent  3 FVulture + 10 FZealot");
  ASSERT_NE(vultures, std::string::npos) << out;
  ASSERT_NE(zealots, std::string::npos) << out;
  ASSERT_NE(opponent, std::string::npos) << out;
  EXPECT_LT(vultures, zealots);
  EXPECT_LT(zealots, opponent);
  const std::size_t kiting = out.find("behaviour kiting", vultures);
  EXPECT_LT(kiting, zealots) << out;
  EXPECT_LT(out.find("behaviour fleeing", zealots), opponent) << out;

  const auto j = nlohmann::json::parse(run("replay info --json " + path).out);
  const auto& types = j["sides"][0]["types"];
  ASSERT_EQ(types.size(), 2u) << j.dump(2);
  EXPECT_EQ(types[0]["name"], "FVulture");
  EXPECT_EQ(types[0]["units"], 3);
  EXPECT_EQ(types[0]["alive"], 3);
  EXPECT_EQ(types[0]["shots"], 57);
  EXPECT_EQ(types[0]["damage_dealt"], 1140.0);
  EXPECT_EQ(types[0]["behaviour"]["label"], "kiting");
  EXPECT_EQ(types[1]["name"], "FZealot");
  EXPECT_EQ(types[1]["units"], 10);
  EXPECT_EQ(types[1]["behaviour"]["label"], "fleeing");
  EXPECT_EQ(types[1]["behaviour"]["shots"], 0);
  EXPECT_EQ(j["sides"][0]["composition"], "3 FVulture + 10 FZealot");
  EXPECT_EQ(j["sides"][1]["types"].size(), 2u);
  // The side as a whole fights, so it does not flee; its label is the kiting.
  EXPECT_EQ(j["sides"][0]["behaviour"]["label"], "kiting");

  // A side of one type lists no types, in text or JSON.
  micro3d::replay::save_replay(path, kiters_and_runners(false));
  const auto one = nlohmann::json::parse(run("replay info --json " + path).out);
  EXPECT_FALSE(one["sides"][0].contains("types")) << one.dump(2);
  EXPECT_EQ(one["sides"][0]["behaviour"]["label"], "kiting");
  EXPECT_EQ(one["sides"][1]["types"].size(), 2u);
  const std::string one_text = run("replay info " + path).out;
  const std::size_t player = one_text.find("  player "), other = one_text.find("  opponent ");
  ASSERT_LT(player, other) << one_text;
  EXPECT_EQ(one_text.substr(player, other - player).find("3 FVulture: alive"), std::string::npos)
      << one_text;
  EXPECT_NE(one_text.find("3 FVulture: alive 3", other), std::string::npos) << one_text;
  fs::remove(path);
}

// The same through the simulator: a shipped mixed scenario recorded, each
// side's two types listed with their own counts and labels, verified.
TEST(ReplayCli, ARecordedMixedSkirmishIsLabelledTypeByType) {
  const std::string path = temp_path("mixed-sim.m3r");
  const CommandResult sim =
      run("simulate --scenario mixed-clumps --seed 4 --ticks 200 --record " + path);
  ASSERT_EQ(sim.code, 0) << sim.err;
  const CommandResult text = run("replay info " + path);
  ASSERT_EQ(text.code, 0) << text.err;
  for (const char* part : {"player    3 FVulture + 10 FZealot", "opponent  3 FVulture + 10 FZealot",
                           "            3 FVulture: alive ", "            10 FZealot: alive "})
    EXPECT_NE(text.out.find(part), std::string::npos) << part << "\n" << text.out;
  const auto j = nlohmann::json::parse(run("replay info --json " + path).out);
  for (int side = 0; side < 2; ++side) {
    const auto& types = j["sides"][side]["types"];
    ASSERT_EQ(types.size(), 2u) << j.dump(2);
    EXPECT_EQ(types[0]["name"], "FVulture");
    EXPECT_EQ(types[0]["units"], 3);
    EXPECT_EQ(types[1]["name"], "FZealot");
    EXPECT_EQ(types[1]["units"], 10);
    // The types' alive, shots and damage add up to the side's.
    EXPECT_EQ(types[0]["alive"].get<int>() + types[1]["alive"].get<int>(),
              j["sides"][side]["alive"]);
    EXPECT_EQ(types[0]["shots"].get<int>() + types[1]["shots"].get<int>(),
              j["sides"][side]["shots"]);
    EXPECT_NEAR(types[0]["damage_dealt"].get<double>() + types[1]["damage_dealt"].get<double>(),
                j["sides"][side]["damage_dealt"].get<double>(), 1e-9);
    for (const auto& t : types) EXPECT_TRUE(t["behaviour"]["label"].is_string());
  }
  EXPECT_EQ(run("replay verify " + path).code, 0);
  fs::remove(path);
}

TEST(ReplayCli, SummaryMediansEachSidesBehaviourOverADirectory) {
  const fs::path dir = temp_path("summary-dir");
  fs::create_directories(dir);
  // Two skirmishes of different lengths, and a file that is not a replay.
  fs::rename(record_one("s1.m3r", 300), dir / "a.m3r");
  fs::rename(record_one("s2.m3r", 600), dir / "b.m3r");
  std::ofstream(dir / "notes.txt") << "not a replay\n";
  const CommandResult text = run("replay summary " + dir.string());
  ASSERT_EQ(text.code, 0) << text.err;
  for (const char* part : {": 2 replays", "3 FVulture", "30 FZealot", "turning", "climb reversals"})
    EXPECT_NE(text.out.find(part), std::string::npos) << part << "\n" << text.out;
  const CommandResult json =
      run("replay summary --json " + dir.string() + " " + (dir / "a.m3r").string());
  ASSERT_EQ(json.code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["sides"][0]["replays"], 2);
  EXPECT_EQ(j[1]["sides"][0]["replays"], 1);
  EXPECT_EQ(j[0]["sides"][1]["composition"], "30 FZealot");
  // One replay's medians are its own metrics.
  const auto info =
      nlohmann::json::parse(run("replay info --json " + (dir / "a.m3r").string()).out);
  for (const char* f : {"turn_rate", "tight_turn_share", "climb_reversals_per_minute", "spread"})
    EXPECT_EQ(j[1]["sides"][0][std::string("median_") + f], info["sides"][0]["behaviour"][f]) << f;
  int labelled = 0;
  for (const auto& [label, n] : j[0]["sides"][0]["labels"].items()) labelled += n.get<int>();
  EXPECT_EQ(labelled, 2);
  expect_bad_input("replay summary /no/such/dir", "/no/such/dir: no such file or directory");
  const fs::path empty = temp_path("summary-empty");
  fs::create_directories(empty);
  expect_bad_input("replay summary " + empty.string(), "no .m3r replays");
  fs::remove_all(dir);
  fs::remove_all(empty);
}

TEST(ReplayCli, VerifyExitCodes) {
  const std::string path = record_one("verify.m3r", 200);
  const CommandResult ok = run("replay verify " + path);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("matches"), std::string::npos);
  // A replay whose frames no longer follow from its inputs: exit 1, one line.
  micro3d::replay::Replay r = micro3d::replay::load_replay(path);
  r.frames[120].hp[5] -= 1;
  micro3d::replay::save_replay(path, r);
  const CommandResult differs = run("replay verify " + path);
  EXPECT_EQ(differs.code, 1);
  EXPECT_EQ(lines(differs.err), 1) << differs.err;
  EXPECT_NE(differs.err.find("tick 120, unit 5: hp"), std::string::npos) << differs.err;
  std::string damaged = temp_path("damaged.m3r");
  fs::copy_file(path, damaged);
  fs::resize_file(damaged, fs::file_size(damaged) - 5);
  expect_bad_input("replay verify " + damaged, "byte offset");
  fs::remove(path);
  fs::remove(damaged);
}

TEST(ReplayCli, ExportHasOneRowPerUnitTick) {
  const std::string path = record_one("export.m3r", 150);
  const auto info = nlohmann::json::parse(run("replay info --json " + path).out);
  const int frames = info["frames"], units = 33;
  const CommandResult csv = run("replay export " + path + " --csv");
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(lines(csv.out), frames * units + 1);
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "tick,time,unit,type,side,x,y,z,vx,vy,vz,hp,cooldown,alive");
  EXPECT_NE(csv.out.find("\n0,0,0,FVulture,player,"), std::string::npos);
  const std::string out = temp_path("export.json");
  const CommandResult json = run("replay export " + path + " --json -o " + out);
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_TRUE(json.out.empty());
  std::ifstream in(out);
  const auto rows = nlohmann::json::parse(in);
  ASSERT_EQ(static_cast<int>(rows.size()), frames * units);
  EXPECT_EQ(rows[units]["tick"], 1);
  EXPECT_EQ(rows[units + 3]["side"], "opponent");
  EXPECT_EQ(rows[units + 3]["type"], "FZealot");
  expect_bad_input("replay export " + path, "choose --csv or --json");
  expect_bad_input("replay export " + path + " --csv --json", "excludes");
  expect_bad_input("replay export " + path + " --csv -o /no/such/dir/x.csv", "does not exist");
  fs::remove(out);
  fs::remove(path);
}

TEST(ReplayCli, BadReplaysAreOneLineAndExitTwo) {
  const std::string path = record_one("bad.m3r", 60);
  const std::string cut = temp_path("cut.m3r");
  fs::copy_file(path, cut);
  fs::resize_file(cut, 100);
  for (const char* sub : {"info", "verify", "export --csv"}) {
    expect_bad_input(std::string("replay ") + sub + " " + cut, cut + ": byte offset");
    expect_bad_input(std::string("replay ") + sub + " /no/such.m3r", "/no/such.m3r: cannot open");
  }
  const std::string text = temp_path("text.m3r");
  std::ofstream(text) << "hello\n";
  expect_bad_input("replay info " + text, "not a micro3d replay");
  expect_bad_input("simulate --scenario random --record /no/such/dir/x.m3r", "does not exist");
  fs::remove(path);
  fs::remove(cut);
  fs::remove(text);
}

TEST(ReplayCli, RecordWritesNamedReplaysAndAnIndex) {
  const std::string dir = temp_path("recrun");
  ASSERT_EQ(run("evolve --config " + kQuick + " --out " + dir + " --generations 2 --quiet").code,
            0);
  const CommandResult r = run("record --run " + dir + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  // The index lists the files; each replay names its member and scenario.
  const micro3d::replay::ReplayIndex index =
      micro3d::replay::read_replay_index(dir + "/replays/index.json");
  EXPECT_EQ(index.title, "quick");
  ASSERT_GE(index.replays.size(), 6u);  // at least the two extremes on three scenarios
  EXPECT_EQ(index.replays.size() % 3, 0u);
  std::set<std::string> roles;
  std::map<std::uint64_t, std::pair<double, double>> sums;  // damage done, the member's
  for (const auto& e : index.replays) {
    ASSERT_TRUE(fs::exists(dir + "/replays/" + e.file)) << e.file;
    EXPECT_EQ(e.member_side, 0);
    const micro3d::replay::MemberReplay m =
        micro3d::replay::read_member_replay(dir + "/replays/" + e.file, e.member_side);
    ASSERT_TRUE(m.has_member);
    EXPECT_NE(e.file.find("_id" + std::to_string(m.member) + "_"), std::string::npos);
    EXPECT_NE(e.file.find(m.scenario), std::string::npos);
    EXPECT_EQ(e.scenario_label, m.scenario);
    roles.insert(m.role);
    sums[m.member].first += m.result.damage_done / 3;
    sums[m.member].second = m.member_damage_done;
  }
  EXPECT_TRUE(roles.count("most-survival") || roles.count("most-damage-done+most-survival"));
  // A member's objectives are the means over the scenarios it was recorded on.
  for (const auto& [member, s] : sums) EXPECT_NEAR(s.first, s.second, 1e-12) << member;
  const std::string first = dir + "/replays/" + index.replays[0].file;
  EXPECT_EQ(run("replay verify " + first).code, 0);

  const std::string rdir = temp_path("recrandom");
  ASSERT_EQ(
      run("record --run " + dir + " --members all --scenarios random:2 --out " + rdir + " --quiet")
          .code,
      0);
  EXPECT_EQ(micro3d::replay::read_replay_index(rdir).replays[0].scenario_label, "random-01");
  expect_bad_input("record --run " + dir + " --members 999999", "no member with id 999999");
  expect_bad_input("record --run " + dir + " --members best", "'best' is not extremes");
  expect_bad_input("record --run " + dir + " --scenarios random:0", "random:0");
  expect_bad_input("record --run " + dir + " --scenarios nowhere", "expected training or random:N");
  expect_bad_input("record --run /no/such/run", "/no/such/run/run.yaml");
  fs::remove_all(dir);
  fs::remove_all(rdir);
}

}  // namespace
