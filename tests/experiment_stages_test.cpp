// micro3d experiment paper at the quick scale, run once (the suite's set-up)
// and checked stage by stage: the runs, the fronts, the generated zealot
// experiment, the statistics, the figures, the replays, the videos and the
// report's table against the files it summarises; then resuming, which
// redoes only the stages whose files are missing. One ctest test (not one
// per case): every case reads the one experiment directory.
#include <gtest/gtest.h>

#include <cairo.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/csv_table.hpp"
#include "experiment/stage_log.hpp"
#include "loaders/experiment_spec.hpp"
#include "nsga2/pareto.hpp"
#include "replays/behaviour_summary.hpp"
#include "replays/member_replay.hpp"
#include "replays/replay_index.hpp"
#include "rundir/run_directory.hpp"
#include "sim/scenario.hpp"
#include "tests/cli_runner.hpp"
#include "tests/experiment_checks.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using namespace micro3d::test;
namespace fs = std::filesystem;

const std::string kQuick = MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml";

class QuickExperiment : public ::testing::Test {
 protected:
  // Small frames: the videos are checked to exist and be whole, not looked at.
  static std::string command() {
    return "experiment paper --scale quick --quiet --video-size 128x72 --out " + dir_.string();
  }
  static void SetUpTestSuite() {
    dir_ = temp_path("stages");
    first_ = run(command());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override { ASSERT_EQ(first_.code, 0) << first_.err; }

  static const fs::path& d() { return dir_; }
  static std::vector<Individual> plast() { return front_file(dir_ / "fronts" / "Plast.csv"); }
  // Stage 7 records P_last's extremes and knee and the zealot run's extremes.
  static std::size_t members() {
    return recorded_members(plast(), true) +
           recorded_members(front_file(dir_ / "runs" / "zealots-seed-01" / "front.csv"), false);
  }

  static fs::path dir_;
  static CommandResult first_;
};

fs::path QuickExperiment::dir_;
CommandResult QuickExperiment::first_;

TEST_F(QuickExperiment, RunsAreFinished) {
  for (const char* run : {"vultures-seed-01", "vultures-seed-02", "zealots-seed-01"}) {
    EXPECT_TRUE(fs::exists(d() / "runs" / run / "front.csv")) << run;
    EXPECT_TRUE(fs::exists(d() / "runs" / run / generation_file_name(7))) << run;
  }
  EXPECT_EQ(
      slurp(d() / "experiment.json")
          .rfind(
              "{\"experiment\":\"paper\",\"scale\":\"quick\",\"chain\":\"baseline\",\"config\":{",
              0),
      0u);
}

// P is the non-dominated subset of U, and every member of U is dominated by
// or equal to a member of P.
TEST_F(QuickExperiment, FrontsAreTheUnionsAndTheirNondominatedSets) {
  for (const char* which : {"0", "last"}) {
    const auto u = front_file(d() / "fronts" / (std::string("U") + which + ".csv"));
    const auto p = front_file(d() / "fronts" / (std::string("P") + which + ".csv"));
    ASSERT_FALSE(p.empty());
    for (const auto& a : p)
      for (const auto& b : u) EXPECT_FALSE(dominates(b.objectives.data(), a.objectives.data(), 2));
    for (const auto& b : u) {
      bool covered = false;
      for (const auto& a : p)
        covered |=
            a.objectives == b.objectives || dominates(a.objectives.data(), b.objectives.data(), 2);
      EXPECT_TRUE(covered);
    }
  }
}

// The zealots evolve against P_last's member with the most damage done, with
// everything else of the scale's experiment.
TEST_F(QuickExperiment, ZealotExperimentPlaysPlastsMostDamage) {
  const ExperimentSpec z = load_experiment((d() / "experiments" / "zealots.yaml").string());
  const ExperimentSpec q = load_experiment(kQuick);
  EXPECT_EQ(z.evolving_side, 1);
  EXPECT_EQ(z.fixed.kind, FixedController::Kind::kChromosome);
  EXPECT_EQ(z.fixed.bits, bits_of(plast().back()));
  EXPECT_EQ(z.scenarios, q.scenarios);
  EXPECT_EQ(z.placements, q.placements);
  EXPECT_EQ(z.placement_seed, q.placement_seed);
  EXPECT_EQ(z.tick_limit, q.tick_limit);
  EXPECT_EQ(z.population, q.population);
  EXPECT_EQ(z.generations, q.generations);
  EXPECT_EQ(z.crossover_probability, q.crossover_probability);
  EXPECT_EQ(z.mutation_probability, q.mutation_probability);
}

TEST_F(QuickExperiment, StatisticsAreWhatEvaluatePrints) {
  const auto stats = nlohmann::json::parse(slurp(d() / "stats" / "evaluations.json"));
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
  EXPECT_EQ(stats["R0"]["count"].get<std::size_t>(), front_file(d() / "fronts" / "P0.csv").size());
  expect_evaluate_reproduces_statistics(d(), kQuick);
}

TEST_F(QuickExperiment, FiguresAreSvgAndPng) {
  for (const char* fig : {"vultures-front-evolution", "zealots-front-evolution", "unions",
                          "random-chromosomes", "random-scenarios"}) {
    const fs::path png = d() / "figures" / (std::string(fig) + ".png");
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
    EXPECT_EQ(cairo_image_surface_get_width(s), 800);
    cairo_surface_destroy(s);
    EXPECT_NE(slurp(d() / "figures" / (std::string(fig) + ".svg")).find("<svg"), std::string::npos);
  }
}

// Each member on the 3 training scenarios; replays/index.json is the groups'
// indexes, their files relative to replays/.
TEST_F(QuickExperiment, ReplaysListEveryMemberOnEveryScenario) {
  const replay::ReplayIndex all = replay::read_replay_index((d() / "replays").string());
  EXPECT_EQ(all.title, "micro3d paper experiment (quick scale)");
  EXPECT_EQ(all.replays.size(), 3 * members());
  std::size_t k = 0;
  for (const char* group : {"vultures", "zealots"})
    for (const auto& e : replay::read_replay_index((d() / "replays" / group).string()).replays) {
      ASSERT_LT(k, all.replays.size());
      EXPECT_EQ(all.replays[k].file, std::string(group) + "/" + e.file);
      EXPECT_EQ(all.replays[k].member_side, std::string(group) == "vultures" ? 0 : 1);
      EXPECT_EQ(all.replays[k++].scenario_label, e.scenario_label);
    }
  for (const auto& e : all.replays) EXPECT_TRUE(fs::exists(d() / "replays" / e.file)) << e.file;
  expect_replays_score_their_members(d());
}

// A video of each member, on its replay with the most action; P_last's
// comparison; a reel of the member videos' replays.
TEST_F(QuickExperiment, VideosShowEachMembersLiveliestReplay) {
  const replay::ReplayIndex all = replay::read_replay_index((d() / "replays").string());
  std::map<std::string, std::pair<double, std::string>> best;  // group-role -> action, label
  for (const auto& e : all.replays) {
    const auto m = replay::read_member_replay((d() / "replays" / e.file).string(), e.member_side);
    const std::string key = e.file.substr(0, e.file.find('/')) + "-" + m.role;
    const double action = m.result.damage_done + (1 - m.result.survival);
    if (!best.count(key) || action > best[key].first) best[key] = {action, e.scenario_label};
  }
  // Each member video with its path figure beside it (micro3d-render paths).
  for (const auto& [key, chosen] : best) {
    EXPECT_TRUE(fs::exists(d() / "videos" / (key + "-" + chosen.second + ".mp4"))) << key;
    EXPECT_TRUE(fs::exists(d() / "videos" / (key + "-" + chosen.second + "-paths.svg"))) << key;
  }
  int videos = 0, figures = 0;
  for (const auto& f : fs::directory_iterator(d() / "videos")) {
    const std::string name = f.path().filename().string();
    const bool figure = name.ends_with("-paths.svg");
    // No temporary left behind: videos and their figures only.
    EXPECT_TRUE(figure || f.path().extension() == ".mp4") << f.path();
    EXPECT_GT(f.file_size(), 1000u) << f.path();
    ++(figure ? figures : videos);
  }
  EXPECT_EQ(videos, static_cast<int>(members()) + 2);  // the members, compare-plast, reel
  EXPECT_EQ(figures, static_cast<int>(members()));
  EXPECT_TRUE(fs::exists(d() / "videos" / "compare-plast.mp4"));
  EXPECT_EQ(replay::read_replay_index((d() / "replays" / "reel.json").string()).replays.size(),
            members());
  // The reel is joined from the member videos (micro3d-render reel --clips):
  // their encoded frames lie in its media data byte for byte. Eight slices
  // of each video's frames, from its first on, are found in the reel (a
  // reel drawn and encoded again, as before, holds at most three of them).
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string reel = bytes(d() / "videos" / "reel.mp4");
  for (const auto& [key, chosen] : best) {
    const std::string clip = bytes(d() / "videos" / (key + "-" + chosen.second + ".mp4"));
    const std::size_t mdat = clip.find("mdat");
    ASSERT_NE(mdat, std::string::npos) << key;
    const std::size_t frames = mdat + 4, length = clip.size() - frames;
    for (std::size_t k = 0; k < 8; ++k) {
      const std::size_t at = frames + length * k / 8;
      ASSERT_LT(at + 4096, clip.size()) << key;
      EXPECT_NE(reel.find(clip.substr(at, 4096)), std::string::npos) << key << ", slice " << k;
    }
  }
}

// The "this run" cell of each row of report.md's table, by its quantity.
std::map<std::string, std::string> report_table(const std::string& report) {
  std::map<std::string, std::string> cells;
  std::istringstream in(report);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    const std::size_t a = line.find(" | "), b = line.find(" | ", a + 3);
    if (b != std::string::npos) cells[line.substr(2, a - 2)] = line.substr(a + 3, b - a - 3);
  }
  return cells;
}

std::string format(const char* f, double a, double b) {
  char s[128];
  std::snprintf(s, sizeof s, f, a, b);
  return s;
}

std::string stats_cell(const nlohmann::json& s) {
  return format("%.3f +- %.3f, ", s["damage_done"]["mean"], s["damage_done"]["std"]) +
         format("%.3f +- %.3f", s["survival"]["mean"], s["survival"]["std"]);
}

// Every number of the table is the run's: P_last's extremes from
// fronts/Plast.csv, the statistics from stats/evaluations.json, and R_last -
// R0 in units of the 'random' scenario's sides.
TEST_F(QuickExperiment, ReportTableHoldsTheRunsNumbers) {
  // The paper's claims, scored by the report stage: claims.json and a
  // section of report.md that agree.
  const auto claims = nlohmann::json::parse(slurp(d() / "claims.json"));
  const std::string report = slurp(d() / "report.md");
  EXPECT_NE(report.find("## The paper's claims: " +
                        std::to_string(claims.at("met_count").get<int>()) + " of 8 met"),
            std::string::npos);
  EXPECT_NE(report.find("`c2_top_damage` "), std::string::npos);
  const auto t = report_table(slurp(d() / "report.md"));
  const auto p = plast();
  const auto s = nlohmann::json::parse(slurp(d() / "stats" / "evaluations.json"));
  EXPECT_EQ(t.at("top of P7 (most survival)"),
            format("%.3f, %.3f", p.front().objectives[0], p.front().objectives[1]));
  EXPECT_EQ(t.at("bottom right of P7 (most damage done)"),
            format("%.3f, %.3f", p.back().objectives[0], p.back().objectives[1]));
  EXPECT_EQ(t.at("random chromosomes, training scenarios (n = 40)"),
            stats_cell(s["random_training"]));
  EXPECT_EQ(t.at("random chromosomes, random scenarios (n = 40)"), stats_cell(s["random_random"]));
  EXPECT_EQ(
      t.at("R0: P0 on random scenarios (n = " + std::to_string(s["R0"]["count"].get<int>()) + ")"),
      stats_cell(s["R0"]));
  EXPECT_EQ(t.at("R7: P7 on random scenarios (n = " + std::to_string(p.size()) + ")"),
            stats_cell(s["Rlast"]));
  int units[2] = {0, 0};
  for (const GroupSpec& g : find_scenario(test::paper_config(), "random").groups)
    units[g.side] += g.count;
  const double zealots = (s["Rlast"]["damage_done"]["mean"].get<double>() -
                          s["R0"]["damage_done"]["mean"].get<double>()) *
                         units[1];
  const double vultures =
      (s["Rlast"]["survival"]["mean"].get<double>() - s["R0"]["survival"]["mean"].get<double>()) *
      units[0];
  EXPECT_EQ(t.at("R7 - R0, in units' worth of hit points"),
            format("%+.1f zealots destroyed, %+.1f vultures surviving", zealots, vultures));
}

// report.md's behaviour rows are `replay summary`'s medians of the same
// replays, folder by folder.
TEST_F(QuickExperiment, ReportBehaviourIsTheReplaysSummary) {
  const std::string report = slurp(d() / "report.md");
  ASSERT_NE(report.find("## Behaviour in the replays"), std::string::npos) << report;
  for (const char* group : {"vultures", "zealots"}) {
    const fs::path folder = d() / "replays" / group;
    std::vector<std::string> files;
    for (const auto& x : replay::read_replay_index((folder / "index.json").string()).replays)
      files.push_back((folder / x.file).string());
    ASSERT_FALSE(files.empty()) << group;
    const auto sides = replay::summarise_replay_files(files);
    for (const auto& side : sides) {
      const std::string row = "| `replays/" + std::string(group) + "` (" +
                              std::to_string(files.size()) + ") | " + side.composition + " | " +
                              replay::label_counts(side) + " | " +
                              format("%.2f | %.2f", side.turn_rate, side.tight_turn_share) + " | ";
      EXPECT_NE(report.find(row), std::string::npos) << row << "\n" << report;
    }
  }
}

// Files under `dir` whose name ends with `ending`.
std::size_t files_ending(const fs::path& dir, const std::string& ending) {
  std::size_t n = 0;
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    n += f.is_regular_file() && name.size() >= ending.size() &&
         name.compare(name.size() - ending.size(), ending.size(), ending) == 0;
  }
  return n;
}

const StageRecord& stage_named(const StageInvocation& inv, const std::string& name) {
  for (const StageRecord& r : inv.stages)
    if (r.name == name) return r;
  throw std::runtime_error("no stage " + name + " in stats/stages.json");
}

StageWork work_of(const StageInvocation& inv) {
  StageWork w;
  for (const StageRecord& r : inv.stages) w += r.work;
  return w;
}

// stats/stages.json: every stage, each having run, with the work the
// directory shows it did.
TEST_F(QuickExperiment, StageRecordCountsWhatTheRunDid) {
  const auto log = read_stage_log(d() / "stats" / "stages.json");
  ASSERT_EQ(log.size(), 1u);
  const StageInvocation& inv = log[0];
  for (const char* name :
       {"run vultures-seed-01", "run vultures-seed-02", "fronts", "experiments/zealots.yaml",
        "run zealots-seed-01", "statistics", "figures", "replays", "video compare-plast.mp4",
        "video reel.mp4", "report", "gallery"})
    EXPECT_NO_THROW(stage_named(inv, name)) << name;
  double seconds = 0;
  for (const StageRecord& r : inv.stages) {
    EXPECT_EQ(r.status, StageStatus::kRan) << r.name;
    EXPECT_GE(r.seconds, r.work.evaluation_seconds) << r.name;
    seconds += r.seconds;
  }
  EXPECT_GE(inv.seconds, seconds);
  // A stage for each video and path figure in videos/, each counting itself.
  const StageWork all = work_of(inv);
  EXPECT_EQ(all[Work::kClips], static_cast<std::int64_t>(files_ending(d() / "videos", ".mp4")));
  EXPECT_EQ(all[Work::kPathFigures],
            static_cast<std::int64_t>(files_ending(d() / "videos", "-paths.svg")));
  EXPECT_GT(all[Work::kClips], 0);
  // The replays: a skirmish for each file.
  EXPECT_EQ(stage_named(inv, "replays").work[Work::kReplaySkirmishes],
            static_cast<std::int64_t>(files_ending(d() / "replays", ".m3r")));
  // The statistics: 40 random chromosomes on the 3 training scenarios and
  // 6 random ones; P0 and P_last on the 6.
  const StageWork& stats = stage_named(inv, "statistics").work;
  EXPECT_EQ(stats[Work::kRandomChromosomeSkirmishes], 40 * (3 + 6));
  EXPECT_EQ(stats[Work::kFrontSkirmishes],
            static_cast<std::int64_t>(
                6 * (front_file(d() / "fronts" / "P0.csv").size() + plast().size())));
  EXPECT_GT(stats.evaluation_seconds, 0);
  // Evolution: the first generation's 16 genomes at least, at most every
  // genome NSGA-II scored (its cache plays a repeated genome once).
  for (const char* run : {"vultures-seed-01", "vultures-seed-02", "zealots-seed-01"}) {
    const StageWork& w = stage_named(inv, std::string("run ") + run).work;
    // generations.csv's last line: "generation,evaluations,...", cumulative.
    std::istringstream lines(slurp(d() / "runs" / run / "generations.csv"));
    std::string line, last;
    while (std::getline(lines, line))
      if (!line.empty()) last = line;
    const std::int64_t scored = std::stoll(split_csv_line(last).at(1));
    EXPECT_GE(w[Work::kEvolutionSkirmishes], 16 * 3) << run;
    EXPECT_LE(w[Work::kEvolutionSkirmishes], 3 * scored) << run;
    EXPECT_GT(w.evaluation_seconds, 0) << run;
  }
  EXPECT_EQ(all[Work::kEvolutionSkirmishes],
            stage_named(inv, "run vultures-seed-01").work[Work::kEvolutionSkirmishes] +
                stage_named(inv, "run vultures-seed-02").work[Work::kEvolutionSkirmishes] +
                stage_named(inv, "run zealots-seed-01").work[Work::kEvolutionSkirmishes]);
  // The table at the end of the run (--quiet here) is the one for this invocation.
  EXPECT_NE(stage_table(inv).find("evolution       3    0"), std::string::npos) << stage_table(inv);
}

std::map<std::string, std::pair<fs::file_time_type, std::string>> snapshot(const fs::path& d) {
  std::map<std::string, std::pair<fs::file_time_type, std::string>> files;
  for (const auto& f : fs::recursive_directory_iterator(d))
    if (f.is_regular_file())
      files[fs::relative(f.path(), d).string()] = {f.last_write_time(), slurp(f.path())};
  return files;
}

// Last: it rewrites files. Every stage done, nothing is written; with a
// stage's file removed, that stage runs again (and the report after it), to
// the same bytes, and nothing before it.
TEST_F(QuickExperiment, ResumingRedoesOnlyWhatIsMissing) {
  const auto before = snapshot(d());
  const CommandResult again = run(command());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(snapshot(d()), before);

  fs::remove(d() / "stats" / "evaluations.json");
  fs::remove(d() / "figures" / "unions.png");
  const CommandResult redo = run(command());
  ASSERT_EQ(redo.code, 0) << redo.err;
  const auto after = snapshot(d());
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [file, was] : before) {
    const auto& now = after.at(file);
    // The report's time line counts this invocation too, and
    // stats/stages.json records the invocation that redid them.
    const bool timed = file == "report.md" || file == "stats/stages.json";
    if (!timed) {
      EXPECT_EQ(now.second, was.second) << file;
    }
    // The gallery reads the report's table, so it is written again after it
    // (the same bytes: the table's numbers did not change).
    // claims.json is the report stage's too: rewritten, the same bytes.
    const bool after_report = file == "gallery/index.html" || file == "claims.json";
    if (timed || after_report || file == "stats/evaluations.json" ||
        file.rfind("figures/", 0) == 0) {
      EXPECT_GT(now.first, was.first) << file;
    } else {
      EXPECT_EQ(now.first, was.first) << file;
    }
  }
  // The timing record: the first invocation as it was (the second, which
  // ran nothing, left no trace), then the one that redid the statistics:
  // every stage, the done ones with no time and no work.
  const auto log = read_stage_log(d() / "stats" / "stages.json");
  ASSERT_EQ(log.size(), 2u);
  ASSERT_EQ(log[1].stages.size(), log[0].stages.size());
  for (std::size_t k = 0; k < log[1].stages.size(); ++k) {
    const StageRecord& r = log[1].stages[k];
    EXPECT_EQ(r.name, log[0].stages[k].name);
    const bool redone =
        r.name == "statistics" || r.name == "figures" || r.name == "report" || r.name == "gallery";
    EXPECT_EQ(r.status, redone ? StageStatus::kRan : StageStatus::kDone) << r.name;
    if (!redone) {
      EXPECT_EQ(r.seconds, 0) << r.name;
      EXPECT_EQ(r.work.counts, StageWork{}.counts) << r.name;
    }
  }
  for (const StageTotal& t : stage_totals(log)) {
    const bool redone =
        t.name == "statistics" || t.name == "figures" || t.name == "report" || t.name == "gallery";
    EXPECT_EQ(t.ran, redone ? 2 : 1) << t.name;
    if (t.name == "statistics") {
      EXPECT_EQ(t.work[Work::kRandomChromosomeSkirmishes], 2 * 360);
    }
  }
}

}  // namespace
}  // namespace micro3d
