// index.json's one writer against its one reader (replays/replay_index.hpp),
// and what a member's replay says of itself (replays/member_replay.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/input_error.hpp"
#include "replays/member_replay.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"

namespace micro3d::replay {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& path) {
  try {
    read_replay_index(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReplayIndex, TheWriterAndTheReaderAgree) {
  const fs::path dir = test::temp_path("index");
  fs::create_directories(dir);
  const ReplayIndex index{
      "micro3d paper experiment (quick scale)",
      {{"vultures/knee_id3_dd0.500_sv0.500_a.m3r", 0, "a"},
       {"zealots/most-survival_id9_dd0.100_sv1.000_random-03.m3r", 1, "random-03"}}};
  write_replay_index((dir / "index.json").string(), index);
  for (const fs::path& p : {dir / "index.json", dir}) {
    const ReplayIndex back = read_replay_index(p.string());
    EXPECT_EQ(back.title, index.title);
    ASSERT_EQ(back.replays.size(), index.replays.size());
    for (std::size_t k = 0; k < index.replays.size(); ++k) {
      EXPECT_EQ(back.replays[k].file, index.replays[k].file);
      EXPECT_EQ(back.replays[k].member_side, index.replays[k].member_side);
      EXPECT_EQ(back.replays[k].scenario_label, index.replays[k].scenario_label);
    }
  }
  EXPECT_EQ(replay_index_json(read_replay_index(dir.string())), replay_index_json(index));
  write_replay_index((dir / "empty.json").string(), {"t", {}});
  EXPECT_TRUE(read_replay_index((dir / "empty.json").string()).replays.empty());
  fs::remove_all(dir);
}

TEST(ReplayIndex, AnythingElseIsRefusedNamingTheFile) {
  const fs::path dir = test::temp_path("bad-index");
  fs::create_directories(dir);
  EXPECT_NE(error_of((dir / "none.json").string()).find("none.json: cannot open file"),
            std::string::npos);
  auto write = [&](const std::string& text) {
    std::ofstream(dir / "i.json") << text;
    return error_of((dir / "i.json").string());
  };
  const std::string prefix = (dir / "i.json").string() + ": not a replay index";
  EXPECT_EQ(write("[1, 2").rfind(prefix, 0), 0u);
  // The index of before: entries with every fact, no format.
  EXPECT_EQ(write(R"({"experiment": "x", "replays": [{"file": "a.m3r", "role": "knee"}]})")
                .rfind(prefix, 0),
            0u);
  const std::string side =
      write(R"({"format": "micro3d-replay-index", "version": 1, "title": "t", "replays": )"
            R"([{"file": "a.m3r", "member_side": "left", "scenario_label": "s"}]})");
  EXPECT_NE(side.find("member_side 'left'"), std::string::npos) << side;
  EXPECT_EQ(
      write(R"({"format": "micro3d-replay-index", "version": 2, "title": "t", "replays": []})")
          .rfind(prefix, 0),
      0u);
  fs::remove_all(dir);
}

// The objectives of each side from a summary: damage dealt over the other
// side's starting hp, 1 - damage taken over its own.
TEST(MemberReplay, ReadsTheMemberAndTheSkirmishFromTheReplay) {
  Replay r;
  r.meta.program = "test";
  r.meta.scenario = "vulture-cloud";
  r.meta.dt = 0.1;
  r.meta.tick_limit = 10;
  r.meta.world_max = {100, 100, 100};
  r.meta.types = {{"FVulture", 80, 64, 256, 1.1, 20}, {"FZealot", 160, 40, 224, 1.24, 32}};
  r.meta.units = {{0, 0}, {1, 1}};
  r.meta.member = {true, "runs/z", "knee", 12, 0.25, 0.75, 1, 3};
  Frame f;
  f.resize(2);
  f.hp = {80, 160};
  f.alive = {1, 1};
  f.hx = {1, 1};
  r.frames = {f};
  r.summary.alive = {1, 1};
  r.summary.damage_dealt = {40, 20};
  r.summary.total_hp = {80, 160};
  r.summary.damage_done = 0.25;
  r.summary.survival = 0.75;
  const std::string path = test::temp_path("member.m3r");
  save_replay(path, r);
  const MemberReplay m = read_member_replay(path, 1);
  EXPECT_TRUE(m.has_member);
  EXPECT_EQ(m.role, "knee");
  EXPECT_EQ(m.member, 12u);
  EXPECT_EQ(m.member_damage_done, 0.25);
  EXPECT_EQ(m.member_survival, 0.75);
  EXPECT_EQ(m.scenario, "vulture-cloud");
  EXPECT_EQ(m.side, 1);
  EXPECT_EQ(m.result.damage_done, 20.0 / 80);
  EXPECT_EQ(m.result.survival, 1 - 40.0 / 160);
  EXPECT_EQ(side_result(r.summary, 0).damage_done, 40.0 / 160);
  EXPECT_EQ(side_result(r.summary, 0).survival, 1 - 20.0 / 80);
  fs::remove(path);
}

}  // namespace
}  // namespace micro3d::replay
