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
