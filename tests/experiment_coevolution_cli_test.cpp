// micro3d experiment coevolution as a user runs it, on a copy of configs/
// whose quick scale is shrunk to seconds: every stage's files exist and
// parse (the runs, the progress measures, the robustness table, the replays
// naming their members, the videos decoding, report.md's sections), and
// running it again does no work.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/cli_runner.hpp"
#include "tests/experiment_checks.hpp"
#include "tests/tiny_configs.hpp"

namespace micro3d::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> csv_lines(const fs::path& p) {
  std::vector<std::string> lines;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

int field_count(const std::string& line) {
  int n = 1;
  for (char ch : line) n += ch == ',';
  return n;
}

// Frames ffprobe decodes from an MP4 (0 when it cannot).
int decoded_frames(const fs::path& video) {
  const CommandResult r = run_program("/usr/bin/ffprobe",
                                      "-v error -count_frames -select_streams v:0 -show_entries "
                                      "stream=nb_read_frames -of csv=p=0 " +
                                          video.string());
  return r.code == 0 ? std::atoi(r.out.c_str()) : 0;
}

TEST(ExperimentCoevolutionCli, EveryStageWritesItsFilesAndAgainDoesNothing) {
  const fs::path configs = tiny_coevolution_configs("coevolution-experiment-configs");
  const fs::path d = temp_path("coevolution-experiment");
  const std::string base = "experiment coevolution --quiet --video-size 160x96 --config-dir " +
                           configs.string() + " --out " + d.string();
  const std::string command = base + " --scale quick";
  const CommandResult first = run(command);
  ASSERT_EQ(first.code, 0) << first.err;

  // 1. The runs.
  for (const char* r : {"coevolution-seed-01", "coevolution-seed-02", "mixed-seed-01"}) {
    EXPECT_TRUE(fs::exists(d / "runs" / r / "checkpoint.json")) << r;
    EXPECT_EQ(csv_lines(d / "runs" / r / "champions.csv").size(), 1u + 3 * 2) << r;
  }
  for (const char* r : {"vultures-seed-01", "zealots-seed-01", "mixed-reference-seed-01"})
    EXPECT_TRUE(fs::exists(d / "runs" / r / "front.csv")) << r;
  const Individual vulture = most_damage(d / "runs" / "vultures-seed-01" / "front.csv");
  EXPECT_NE(slurp(d / "experiments" / "zealots.yaml").find(bits_of(vulture)), std::string::npos);

  // 2. The progress measures: 3 x 3 champions' games, 3 + 3 scores.
  for (const char* r : {"coevolution-seed-01", "coevolution-seed-02", "mixed-seed-01"}) {
    const auto ciao = csv_lines(d / "runs" / r / "ciao.csv");
    ASSERT_EQ(ciao.size(), 1u + 9) << r;
    EXPECT_EQ(ciao[0].rfind("generation0,id0,generation1,id1,", 0), 0u) << ciao[0];
    const auto master = csv_lines(d / "runs" / r / "master_tournament.csv");
    EXPECT_EQ(master.size(), 1u + 6) << r;
    for (const std::string kind : {"ciao-", "master-"}) {
      EXPECT_GT(fs::file_size(d / "figures" / (kind + r + ".png")), 0u) << kind << r;
      EXPECT_EQ(slurp(d / "figures" / (kind + r + ".svg")).rfind("<?xml", 0), 0u) << kind << r;
    }
  }

  // 3. The robustness table: 8 + 7 rows per seed with both scenario sets,
  // 7 mixed rows on the training scenarios; scores are shares.
  const auto rows = csv_lines(d / "robustness.csv");
  ASSERT_EQ(rows.size(), 1u + 2 * (4 + 7 * 2) + 7);
  EXPECT_EQ(field_count(rows[0]), 11);
  int random = 0, mixed = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(field_count(rows[k]), 11) << rows[k];
    random += rows[k].find(",random:2,2,") != std::string::npos;
    mixed += rows[k].rfind("mixed,", 0) == 0;
    const double sv = std::atof(rows[k].substr(rows[k].rfind(',') + 1).c_str());
    EXPECT_GE(sv, 0.0);
    EXPECT_LE(sv, 1.0);
  }
  EXPECT_EQ(random, 4 + 7 * 2);
  EXPECT_EQ(mixed, 7);
  // The table scores with evolution's problem what the co-evolution's game
  // played: a final champion against the other side's final champion, on
  // the training scenarios, is ciao.csv's last cell, bit for bit.
  for (const char* r : {"coevolution-seed-01", "coevolution-seed-02", "mixed-seed-01"}) {
    const std::vector<std::string> cell = fields(csv_lines(d / "runs" / r / "ciao.csv").back());
    const std::string seed = r == std::string("coevolution-seed-02") ? "seed 2" : "seed 1";
    const std::string group = r == std::string("mixed-seed-01") ? "mixed" : "vultures-zealots";
    int found = 0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const std::vector<std::string> f = fields(rows[k]);
      if (f[0] != group || f[2] != "co-evolved" || f[3] != "player" || f[5] != "co-evolved" ||
          f[7] != "training" || f[1].find(seed) == std::string::npos)
        continue;
      ++found;
      EXPECT_EQ(std::stod(f[9]), std::stod(cell[4])) << r << ": " << rows[k];
      EXPECT_EQ(std::stod(f[10]), std::stod(cell[5])) << r << ": " << rows[k];
    }
    EXPECT_EQ(found, 1) << r;
  }

  // 4. Replays naming their members, and videos that decode.
  const std::string arms = slurp(d / "replays" / "arms-race" / "index.json");
  for (const char* gen : {"gen-000_", "gen-002_"}) EXPECT_NE(arms.find(gen), std::string::npos);
  std::size_t replays = 0;
  for (const char* group : {"arms-race", "final", "mixed-final"})
    for (const auto& f : fs::directory_iterator(d / "replays" / group)) {
      if (f.path().extension() != ".m3r") continue;
      ++replays;
      const CommandResult info = run("replay info --json " + f.path().string());
      ASSERT_EQ(info.code, 0) << info.err;
      EXPECT_NE(info.out.find("champion"), std::string::npos) << info.out;
      const std::string origin = group == std::string("mixed-final")
                                     ? "runs/mixed-seed-01/player"
                                     : "runs/coevolution-seed-01/player";
      EXPECT_NE(info.out.find(origin), std::string::npos) << info.out;
      EXPECT_EQ(run("replay verify " + f.path().string()).code, 0) << f.path();
    }
  EXPECT_EQ(replays, 2u + 3 + 3);
  EXPECT_GT(decoded_frames(d / "videos" / "arms-race.mp4"), 0);
  EXPECT_GT(decoded_frames(d / "videos" / "compare-final.mp4"), 0);
  EXPECT_GT(decoded_frames(d / "videos" / "compare-mixed.mp4"), 0);

  // 5. The report.
  const std::string report = slurp(d / "report.md");
  for (const char* section :
       {"## What ran", "## Final champions", "## Progress measures", "## Robustness",
        "### Is co-evolved micro more robust than one-sided micro?", "## Replays and videos",
        "videos/arms-race.mp4", "figures/ciao-coevolution-seed-01.svg"})
    EXPECT_NE(report.find(section), std::string::npos) << section;

  // Again: nothing is redone.
  std::map<std::string, fs::file_time_type> times;
  for (const auto& f : fs::recursive_directory_iterator(d))
    if (f.is_regular_file()) times[f.path().string()] = f.last_write_time();
  const CommandResult second = run(command);
  ASSERT_EQ(second.code, 0) << second.err;
  for (const auto& [file, time] : times) EXPECT_EQ(fs::last_write_time(file), time) << file;

  // A removed measure is redone, with the report after it, and nothing else.
  fs::remove(d / "runs" / "mixed-seed-01" / "ciao.csv");
  ASSERT_EQ(run(command).code, 0);
  EXPECT_TRUE(fs::exists(d / "runs" / "mixed-seed-01" / "ciao.csv"));
  EXPECT_GT(fs::last_write_time(d / "report.md"), times[(d / "report.md").string()]);
  EXPECT_EQ(fs::last_write_time(d / "robustness.csv"), times[(d / "robustness.csv").string()]);

  expect_bad_input(base + " --scale huge", "--scale 'huge'");
  // Another scale, or the paper experiment, over this directory is refused.
  EXPECT_EQ(slurp(d / "experiment.json")
                .rfind("{\"experiment\":\"coevolution\",\"scale\":\"quick\",\"config\":{", 0),
            0u);
  expect_bad_input(
      base + " --scale full",
      "holds the coevolution experiment at scale quick, not the coevolution "
      "experiment at scale full; continue it with `experiment coevolution --scale quick`");
  expect_bad_input("experiment paper --quiet --scale quick --out " + d.string(),
                   "holds the coevolution experiment at scale quick, not the paper experiment");
  // A reel scenario the co-evolution does not train on is refused before
  // any stage runs.
  const fs::path settings = configs / "experiments" / "coevolution-experiment.yaml";
  std::string text = slurp(settings);
  text.replace(text.rfind("reel_scenario: vulture-cloud"), 28, "reel_scenario: mixed-clumps");
  write_file(settings, text);
  const std::string fresh = temp_path("coevolution-experiment-refused");
  expect_bad_input("experiment coevolution --quiet --scale quick --config-dir " + configs.string() +
                       " --out " + fresh,
                   "reel_scenario 'mixed-clumps'");
  EXPECT_FALSE(fs::exists(fs::path(fresh) / "runs"));
}

}  // namespace
}  // namespace micro3d::test
