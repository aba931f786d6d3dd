// micro3d coevolve and coevolve-measures as a user runs them: the run
// directory, --threads and --resume never changing a byte, the measures'
// files, and bad input refused with one line and exit code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

namespace micro3d::test {
namespace {

namespace fs = std::filesystem;

const std::string kQuick = MICRO3D_TEST_CONFIG_DIR "/experiments/coevolution-quick.yaml";

// The checkpoint and run.yaml hold the wall-clock seconds and the command.
const std::set<std::string> kClockFiles{"checkpoint.json", "run.yaml"};

TEST(CoevolveCli, HelpNamesTheOptions) {
  const CommandResult r = run("coevolve --help");
  EXPECT_EQ(r.code, 0);
  for (const char* option :
       {"--config", "--out", "--seed", "--generations", "--threads", "--resume", "--quiet"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  EXPECT_EQ(run("coevolve-measures --help").code, 0);
}

TEST(CoevolveCli, ThreadsAndResumeNeverChangeAByte) {
  const std::string one = temp_path("co_one"), two = temp_path("co_two"),
                    split = temp_path("co_split");
  const std::string base = "coevolve --config " + kQuick + " --seed 4 --quiet --generations 3";
  CommandResult r = run(base + " --out " + one + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(base + " --out " + two + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(one, two, kClockFiles);
  for (const char* f : {"run.yaml", "generations.csv", "champions.csv", "hall_of_fame.csv",
                        "opponents.csv", "games/gen-002.csv", "player/front.csv",
                        "opponent/population/gen-002.csv", "checkpoint.json"})
    EXPECT_TRUE(fs::exists(one + "/" + f)) << f;

  r = run("coevolve --config " + kQuick + " --seed 4 --quiet --generations 2 --out " + split);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("coevolve --config " + kQuick + " --quiet --resume --generations 3 --out " + split);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_run(one, split, kClockFiles);
  EXPECT_EQ(slurp(one + "/run.yaml").size() > 0, true);

  expect_bad_input("coevolve --config " + kQuick + " --out " + one, "already holds a run");
  expect_bad_input("coevolve --config " + kQuick + " --out " + one + " --resume --seed 9", "seed");

  // The measures: 3 x 3 champions, and a master-tournament row each.
  r = run("coevolve-measures --run " + one + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream ciao(slurp(one + "/ciao.csv"));
  std::string line;
  int rows = -1;
  while (std::getline(ciao, line)) ++rows;
  EXPECT_EQ(rows, 9);
  std::istringstream master(slurp(one + "/master_tournament.csv"));
  rows = -1;
  while (std::getline(master, line)) ++rows;
  EXPECT_EQ(rows, 6);
  for (const char* kind : {"ciao", "master-tournament"}) {
    const std::string png = one + "/" + kind + ".png";
    r = run(std::string("plot --run ") + one + " --kind " + kind + " --out " + png);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_GT(fs::file_size(png), 1000u) << kind;
  }
  expect_bad_input("coevolve-measures --run " + temp_path("nothing"), "no run.yaml");
  fs::remove_all(one), fs::remove_all(two), fs::remove_all(split);
}

// Ctrl-C: the generation in progress is written, exit code 130, and
// --resume continues from it.
TEST(CoevolveCli, InterruptStopsAtAConsistentCheckpoint) {
  const std::string dir = temp_path("co_interrupted");
  const CommandResult r = run_interrupted(
      "coevolve --config " + kQuick + " --out " + dir + " --generations 500 --threads 1 --quiet",
      dir + "/generations.csv");
  ASSERT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  std::istringstream counts(slurp(dir + "/generations.csv"));
  std::string line, last;
  while (std::getline(counts, line)) last = line;
  const int done = std::stoi(last.substr(0, last.find(',')));
  EXPECT_GE(done, 0);
  char games[32];
  std::snprintf(games, sizeof games, "/games/gen-%03d.csv", done);
  EXPECT_TRUE(fs::exists(dir + games)) << games;
  const CommandResult more =
      run("coevolve --config " + kQuick + " --out " + dir + " --resume --generations " +
          std::to_string(done + 2) + " --quiet");
  EXPECT_EQ(more.code, 0) << more.err;
  std::istringstream after(slurp(dir + "/generations.csv"));
  int rows = -1;
  while (std::getline(after, line)) ++rows;
  EXPECT_EQ(rows, done + 2);
  fs::remove_all(dir);
}

TEST(CoevolveCli, BadConfigurationsExitTwoWithOneLine) {
  const std::string bad = temp_path("bad.yaml");
  std::string text = slurp(kQuick);
  std::ofstream(bad) << text << "extra_key: 1\n";
  expect_bad_input("coevolve --config " + bad + " --out " + temp_path("b1"), "extra_key");
  std::string too_many = text;
  too_many.replace(too_many.find("sample: 2"), 9, "sample: 20");
  std::ofstream(bad) << too_many;
  expect_bad_input("coevolve --config " + bad + " --out " + temp_path("b2"), "opponents.sample");
  std::string typo = text;
  typo.replace(typo.find("sampling: shared"), 16, "sampling: sharde");
  std::ofstream(bad) << typo;
  expect_bad_input("coevolve --config " + bad + " --out " + temp_path("b3"), "sharde");
  std::string unknown = text;
  unknown.replace(unknown.find("clump-vs-clump"), 14, "no-such-map");
  std::ofstream(bad) << unknown;
  expect_bad_input("coevolve --config " + bad + " --out " + temp_path("b4"), "no-such-map");
  expect_bad_input("coevolve --config " + kQuick + " --out " + temp_path("b5") + " --threads 0",
                   "--threads");
  EXPECT_FALSE(fs::exists(temp_path("b1")));
  fs::remove(bad);
}

}  // namespace
}  // namespace micro3d::test
