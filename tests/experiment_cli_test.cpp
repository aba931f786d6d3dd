// micro3d experiment paper at the quick scale: every stage's files exist and
// parse, the non-dominated sets are right, and a second invocation resumes
// (changes nothing that was done).
#include <gtest/gtest.h>

#include <cairo.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "evolve/pareto.hpp"
#include "evolve/run_files.hpp"
#include "tests/cli_runner.hpp"

namespace {

using namespace micro3d::test;
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<micro3d::Individual> front_file(const fs::path& p) {
  return micro3d::read_population_csv(p.string(), {"damage_done", "survival"});
}

TEST(ExperimentCli, QuickPaperPipelineWritesEveryStageAndResumes) {
  const std::string dir = temp_path("paper");
  // Small frames: the videos are checked to exist and be whole, not looked at.
  const std::string command = "experiment paper --scale quick --quiet --video-size 128x72 --out ";
  const CommandResult first = run(command + dir);
  ASSERT_EQ(first.code, 0) << first.err;
  const fs::path d(dir);
  for (const char* run : {"vultures-seed-01", "vultures-seed-02", "zealots-seed-01"})
    EXPECT_TRUE(fs::exists(d / "runs" / run / "front.csv")) << run;

  // P is the non-dominated subset of U, and every member of U is dominated
  // by or equal to a member of P.
  for (const char* which : {"0", "last"}) {
    const auto u = front_file(d / "fronts" / (std::string("U") + which + ".csv"));
    const auto p = front_file(d / "fronts" / (std::string("P") + which + ".csv"));
    ASSERT_FALSE(p.empty());
    for (const auto& a : p)
      for (const auto& b : u)
        EXPECT_FALSE(micro3d::dominates(b.objectives.data(), a.objectives.data(), 2));
    for (const auto& b : u) {
      bool covered = false;
      for (const auto& a : p)
        covered |= a.objectives == b.objectives ||
                   micro3d::dominates(a.objectives.data(), b.objectives.data(), 2);
      EXPECT_TRUE(covered);
    }
  }
  // The zealots' fixed vulture is P_last's member with the most damage done.
  const auto plast = front_file(d / "fronts" / "Plast.csv");
  std::string bits;
  for (auto bit : plast.back().genome) bits += bit ? '1' : '0';
  EXPECT_NE(slurp(d / "experiments" / "zealots.yaml").find(bits), std::string::npos);

  const auto stats = nlohmann::json::parse(slurp(d / "stats" / "evaluations.json"));
  for (const char* key : {"random_training", "random_random", "R0", "Rlast"}) {
    ASSERT_TRUE(stats.contains(key)) << key;
    for (const char* objective : {"damage_done", "survival"}) {
      const double mean = stats[key][objective]["mean"], sd = stats[key][objective]["std"];
      EXPECT_GE(mean, 0);
      EXPECT_LE(mean, 1);
      EXPECT_GE(sd, 0);
    }
  }
  EXPECT_EQ(stats["random_training"]["count"], 40);
  EXPECT_EQ(stats["R0"]["count"].get<std::size_t>(), front_file(d / "fronts" / "P0.csv").size());

  for (const char* fig : {"vultures-front-evolution", "zealots-front-evolution", "unions",
                          "random-chromosomes", "random-scenarios"}) {
    const fs::path png = d / "figures" / (std::string(fig) + ".png");
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
    EXPECT_EQ(cairo_image_surface_get_width(s), 800);
    cairo_surface_destroy(s);
    EXPECT_NE(slurp(d / "figures" / (std::string(fig) + ".svg")).find("<svg"), std::string::npos);
  }
  const std::string report = slurp(d / "report.md");
  EXPECT_NE(report.find("| top of P7"), std::string::npos) << report;
  EXPECT_NE(report.find("0.87, 1.0"), std::string::npos);
  EXPECT_NE(report.find("zealots destroyed"), std::string::npos);
  EXPECT_NE(report.find("![FVultures evolving"), std::string::npos);
  EXPECT_NE(report.find("`videos/reel.mp4`"), std::string::npos);

  // Again: everything is found done; the results are the same bytes.
  const std::string front_before = slurp(d / "runs" / "vultures-seed-01" / "front.csv");
  const std::string stats_before = slurp(d / "stats" / "evaluations.json");
  // Stage 7: P_last's extremes and knee (3 members) and the zealot run's
  // extremes (2), each recorded on the 3 training scenarios; a video of each
  // member, the comparison of P_last's and a reel of the five member videos.
  const auto index = nlohmann::json::parse(slurp(d / "replays" / "index.json"));
  EXPECT_EQ(index["replays"].size(), 15u);
  for (const auto& entry : index["replays"])
    EXPECT_TRUE(fs::exists(d / "replays" / entry["file"].get<std::string>())) << entry["file"];
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "replays" / "reel.json"))["replays"].size(), 5u);
  // The runs share their placements, so each replayed member scores, as the
  // mean over the training scenarios, exactly what it scored in its run.
  for (const char* group : {"vultures", "zealots"}) {
    std::map<std::uint64_t, std::array<double, 4>> sums;  // dd, sv, member dd, member sv
    const auto part = nlohmann::json::parse(slurp(d / "replays" / group / "index.json"));
    for (const auto& e : part["replays"]) {
      auto& s = sums[e["member"].get<std::uint64_t>()];
      s[0] += e["damage_done"].get<double>() / 3;
      s[1] += e["survival"].get<double>() / 3;
      s[2] = e["member_damage_done"].get<double>();
      s[3] = e["member_survival"].get<double>();
    }
    for (const auto& [member, s] : sums) {
      EXPECT_NEAR(s[0], s[2], 1e-12) << group << " member " << member;
      EXPECT_NEAR(s[1], s[3], 1e-12) << group << " member " << member;
    }
  }
  int videos = 0;
  for (const auto& f : fs::directory_iterator(d / "videos")) {
    EXPECT_EQ(f.path().extension(), ".mp4") << f.path();  // no temporary left behind
    EXPECT_GT(f.file_size(), 1000u) << f.path();
    ++videos;
  }
  EXPECT_EQ(videos, 7);  // 5 members, compare-plast.mp4, reel.mp4
  EXPECT_TRUE(fs::exists(d / "videos" / "compare-plast.mp4"));
  EXPECT_TRUE(fs::exists(d / "videos" / "reel.mp4"));

  const auto reel_time = fs::last_write_time(d / "videos" / "reel.mp4");
  const CommandResult second = run(command + dir);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_EQ(slurp(d / "runs" / "vultures-seed-01" / "front.csv"), front_before);
  EXPECT_EQ(slurp(d / "stats" / "evaluations.json"), stats_before);
  EXPECT_EQ(fs::last_write_time(d / "videos" / "reel.mp4"), reel_time);
  fs::remove_all(dir);
}

TEST(ExperimentCli, BadScaleIsBadInput) {
  expect_bad_input("experiment paper --scale huge --out " + temp_path("x"), "--scale");
  expect_bad_input("experiment paper", "--out");
  expect_bad_input("experiment paper --video-size 100 --out " + temp_path("x"), "--video-size");
  expect_bad_input("experiment paper --video-size 15x16 --out " + temp_path("x"), "--video-size");
  expect_bad_input("experiment paper --render /nonexistent/micro3d-render --out " + temp_path("x"),
                   "--render");
}

}  // namespace
