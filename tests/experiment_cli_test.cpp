// micro3d experiment paper as a user runs it: the paper chain's stages in
// order, its chain kept on resuming, the configured default, and bad input.
// The baseline chain's stages one by one: tests/experiment_stages_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "tests/cli_runner.hpp"
#include "tests/experiment_checks.hpp"
#include "tests/test_files.hpp"

namespace {

using namespace micro3d::test;
namespace fs = std::filesystem;

TEST(ExperimentCli, PaperChainRunsItsStagesInOrderAndKeepsItsChain) {
  const std::string dir = temp_path("paper-chain");
  const fs::path d(dir);
  const std::string command = "experiment paper --scale quick --quiet --no-videos --out " + dir;
  const CommandResult first = run(command + " --chain paper");
  ASSERT_EQ(first.code, 0) << first.err;
  for (const char* r :
       {"vultures-baseline-seed-01", "zealots-seed-01", "vultures-seed-01", "vultures-seed-02"})
    EXPECT_TRUE(fs::exists(d / "runs" / r / "front.csv")) << r;
  for (const char* f : {"fronts/U0.csv", "fronts/Ulast.csv", "fronts/P0.csv", "fronts/Plast.csv",
                        "stats/evaluations.json", "figures/vultures-front-evolution.png",
                        "figures/zealots-front-evolution.png", "figures/unions.png",
                        "replays/index.json", "report.md"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  EXPECT_EQ(
      slurp(d / "experiment.json")
          .rfind("{\"experiment\":\"paper\",\"scale\":\"quick\",\"chain\":\"paper\",\"config\":{",
                 0),
      0u);

  // Each generated experiment file plays the front member with the most
  // damage done of the stage before, and names it.
  const auto vulture = most_damage(d / "runs" / "vultures-baseline-seed-01" / "front.csv");
  const std::string zealots_yaml = slurp(d / "experiments" / "zealots.yaml");
  EXPECT_NE(zealots_yaml.find(bits_of(vulture)), std::string::npos);
  EXPECT_NE(zealots_yaml.find("member " + std::to_string(vulture.id) +
                              " of runs/vultures-baseline-seed-01/front.csv"),
            std::string::npos)
      << zealots_yaml;
  const auto zealot = most_damage(d / "runs" / "zealots-seed-01" / "front.csv");
  const std::string vultures_yaml = slurp(d / "experiments" / "vultures.yaml");
  EXPECT_NE(vultures_yaml.find(bits_of(zealot)), std::string::npos);
  const std::string named =
      "member " + std::to_string(zealot.id) + " of runs/zealots-seed-01/front.csv";
  EXPECT_NE(vultures_yaml.find(named), std::string::npos) << vultures_yaml;
  const std::string report = slurp(d / "report.md");
  EXPECT_NE(report.find("quick scale, paper chain"), std::string::npos);
  EXPECT_NE(report.find("| FVultures (the first experiment), seed 1 |"), std::string::npos);
  EXPECT_NE(report.find(named), std::string::npos) << report;

  // P_last's replays play that zealot; the statistics are against it too.
  expect_replays_score_their_members(d);
  expect_evaluate_reproduces_statistics(d, (d / "experiments" / "vultures.yaml").string());

  // Again: every stage is found done and left alone.
  std::map<std::string, fs::file_time_type> times;
  for (const auto& f : fs::recursive_directory_iterator(d / "runs"))
    if (f.is_regular_file()) times[f.path().string()] = f.last_write_time();
  const std::string stats = slurp(d / "stats" / "evaluations.json");
  const CommandResult second = run(command + " --chain paper");
  ASSERT_EQ(second.code, 0) << second.err;
  for (const auto& [file, time] : times) EXPECT_EQ(fs::last_write_time(file), time) << file;
  EXPECT_EQ(slurp(d / "stats" / "evaluations.json"), stats);

  // Another chain (named, or the configured default, baseline), another
  // scale or the other experiment is refused before anything runs, saying
  // how to continue.
  const std::string holds = "holds the paper experiment at scale quick with the paper chain";
  expect_bad_input(command + " --chain baseline", holds);
  expect_bad_input(command, holds + ", not the paper experiment at scale quick with the baseline");
  expect_bad_input("experiment paper --scale full --chain paper --quiet --out " + dir,
                   holds +
                       ", not the paper experiment at scale full with the paper chain; "
                       "continue it with `experiment paper --scale quick --chain paper`");
  expect_bad_input("experiment coevolution --scale quick --quiet --out " + dir,
                   holds + ", not the coevolution experiment");
  // The default is configuration: with a copy of configs/ whose quick scale
  // chains as the paper, the directory continues without --chain.
  const fs::path configs = temp_path("paper-chain-configs");
  fs::create_directories(configs);
  for (const char* f : {"world.yaml", "units.yaml", "scenarios.yaml", "baseline.yaml"})
    fs::copy_file(fs::path(MICRO3D_TEST_CONFIG_DIR) / f, configs / f);
  fs::copy(fs::path(MICRO3D_TEST_CONFIG_DIR) / "experiments", configs / "experiments");
  std::string settings = slurp(configs / "experiments" / "paper.yaml");
  const std::string quick = "experiment: quick.yaml\n      chain: baseline";
  ASSERT_NE(settings.find(quick), std::string::npos);
  settings.replace(settings.find(quick), quick.size(),
                   "experiment: quick.yaml\n      chain: paper");
  std::ofstream(configs / "experiments" / "paper.yaml") << settings;
  // This directory was made with configs/ itself: another paper.yaml is
  // another configuration, refused naming the file.
  expect_bad_input(command + " --config-dir " + configs.string(), "paper.yaml: differs");
  const std::string fresh = temp_path("paper-chain-configured");
  const CommandResult configured = run("experiment paper --scale quick --quiet --no-videos --out " +
                                       fresh + " --config-dir " + configs.string());
  EXPECT_EQ(configured.code, 0) << configured.err;
  EXPECT_NE(slurp(fs::path(fresh) / "experiment.json").find("\"chain\":\"paper\""),
            std::string::npos);
  fs::remove_all(fresh);
  // A directory from before experiment.json: its chain.json names the
  // chain, and any scale continues it; with neither file its runs were of
  // the baseline chain, the only one there was.
  fs::remove(d / "experiment.json");
  write_file(d / "chain.json", "{\"chain\":\"paper\"}\n");
  expect_bad_input(command + " --chain baseline",
                   "holds the paper experiment with the paper chain");
  const CommandResult legacy = run(command + " --chain paper");
  EXPECT_EQ(legacy.code, 0) << legacy.err;
  EXPECT_NE(slurp(d / "experiment.json").find("\"scale\":\"quick\""), std::string::npos);
  fs::remove(d / "experiment.json");
  fs::remove(d / "chain.json");
  expect_bad_input(command + " --chain paper",
                   "holds the paper experiment with the baseline chain");
  fs::remove_all(dir);
  fs::remove_all(configs);
}

// Issue 17's defect: an edit of the configuration under an existing
// directory used to be taken up by whichever stages ran next, mixing two
// models in one report. Now it is refused, naming the file, even when some
// outputs were removed by hand; --redo-changed redoes what reads it.
TEST(ExperimentCli, AChangedConfigurationIsRefusedOrRedone) {
  const fs::path configs = temp_path("changed-configs");
  fs::copy(MICRO3D_TEST_CONFIG_DIR, configs,
           fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  const std::string dir = temp_path("changed");
  const fs::path d(dir);
  const std::string command = "experiment paper --scale quick --quiet --no-videos --out " + dir +
                              " --config-dir " + configs.string();
  ASSERT_EQ(run(command).code, 0);
  const std::string stats = slurp(d / "stats" / "evaluations.json");
  const std::string run_yaml = slurp(d / "runs" / "vultures-seed-01" / "run.yaml");
  std::string units = slurp(configs / "units.yaml");
  const std::string hp = "hp: 80";
  ASSERT_NE(units.find(hp), std::string::npos);
  units.replace(units.find(hp), hp.size(), "hp: 40");
  write_file(configs / "units.yaml", units);
  expect_bad_input(command, "units.yaml: differs from the units.yaml that " + dir);
  fs::remove_all(d / "stats");
  expect_bad_input(command, "--redo-changed");
  EXPECT_FALSE(fs::exists(d / "stats"));  // nothing ran

  const CommandResult redo = run(command + " --redo-changed");
  ASSERT_EQ(redo.code, 0) << redo.err;
  EXPECT_NE(slurp(d / "stats" / "evaluations.json"), stats);
  // The runs were made again, with the new configuration's digest.
  EXPECT_NE(slurp(d / "runs" / "vultures-seed-01" / "run.yaml"), run_yaml);
  EXPECT_EQ(run(command).code, 0);  // the new configuration is the directory's now

  // The render style alone: only the videos and the gallery are redone.
  const auto front_time = fs::last_write_time(d / "runs" / "vultures-seed-01" / "front.csv");
  write_file(configs / "render.yaml", slurp(configs / "render.yaml") + "# restyled\n");
  expect_bad_input(command, "render.yaml: differs");
  const CommandResult restyle = run(command + " --redo-changed");
  ASSERT_EQ(restyle.code, 0) << restyle.err;
  EXPECT_EQ(fs::last_write_time(d / "runs" / "vultures-seed-01" / "front.csv"), front_time);
  EXPECT_TRUE(fs::exists(d / "gallery" / "index.html"));

  // A run under the directory is checked itself when it is resumed: its
  // seed, and its configuration with the first key that differs named.
  const fs::path run1 = d / "runs" / "vultures-seed-01";
  const std::string stored = slurp(run1 / "run.yaml");
  fs::remove(run1 / "front.csv");
  std::string reseeded = stored;
  ASSERT_NE(reseeded.find("seed: 1\n"), std::string::npos);
  reseeded.replace(reseeded.find("seed: 1\n"), 8, "seed: 5\n");
  write_file(run1 / "run.yaml", reseeded);
  expect_bad_input(command, "vultures-seed-01: the run has seed 5, not 1");
  std::string edited = stored;
  ASSERT_NE(edited.find("population: 16"), std::string::npos);
  edited.replace(edited.find("population: 16"), 14, "population: 18");
  write_file(run1 / "run.yaml", edited);
  expect_bad_input(command,
                   "vultures-seed-01: the run was made with a different configuration "
                   "(ga.population: 18 against 16 now)");
  fs::remove_all(d);
  fs::remove_all(configs);
}

// Ctrl-C during a run stage: the run stops at its checkpoint and the
// command exits 130, as `evolve` does (not 2, bad input), saying how to go on.
TEST(ExperimentCli, InterruptExitsOneThirty) {
  const std::string dir = temp_path("paper-interrupted");
  const std::string command =
      "experiment paper --scale quick --quiet --no-videos --threads 1 --out " + dir;
  const CommandResult r = run_interrupted(command, dir + "/runs/vultures-seed-01/generations.csv");
  ASSERT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted; run the same command again to continue"), std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

TEST(ExperimentCli, BadScaleIsBadInput) {
  expect_bad_input("experiment paper --scale huge --out " + temp_path("x"), "--scale");
  expect_bad_input("experiment paper", "--out");
  expect_bad_input("experiment paper --video-size 100 --out " + temp_path("x"), "--video-size");
  expect_bad_input("experiment paper --video-size 15x16 --out " + temp_path("x"), "--video-size");
  expect_bad_input("experiment paper --chain coevolved --out " + temp_path("x"), "--chain");
  expect_bad_input("experiment paper --render /nonexistent/micro3d-render --out " + temp_path("x"),
                   "--render");
}

}  // namespace
