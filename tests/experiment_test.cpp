// The experiment library in-process: the one rule that decides a stage is
// done, which replay gets a video, finding micro3d-render and its command
// line, the generated experiment files read back by the loader, and the
// timing record of the stages.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <time.h>
#include <bit>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "base/input_error.hpp"
#include "experiment/coevolution_videos.hpp"
#include "experiment/paper_statistics_stage.hpp"
#include "experiment/score_checkpoint.hpp"
#include "experiment/stage.hpp"
#include "experiment/stage_experiment.hpp"
#include "experiment/stage_log.hpp"
#include "experiment/video_choice.hpp"
#include "experiment/video_renderer.hpp"
#include "loaders/experiment_spec.hpp"
#include "sim/chromosome.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class TempDir {
 public:
  explicit TempDir(const std::string& name) : path_(test::temp_path(name)) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void touch(const fs::path& p, fs::file_time_type t) {
  if (!fs::exists(p)) std::ofstream(p) << "x";
  fs::last_write_time(p, t);
}

// --- the statistics' checkpoints -----------------------------------------

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_lines(const fs::path& p, const std::vector<std::string>& lines) {
  std::ofstream out(p);
  for (const std::string& line : lines) out << line << "\n";
}

void expect_same_stats(const report::ObjectiveStats& a, const report::ObjectiveStats& b) {
  EXPECT_EQ(a.count, b.count);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.mean[k]), std::bit_cast<std::uint64_t>(b.mean[k]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.std[k]), std::bit_cast<std::uint64_t>(b.std[k]));
  }
}

// A statistics evaluation killed part way resumes from the scores it kept:
// the genomes kept are not played again, and the statistics are those of a
// run straight through, bit for bit. A checkpoint made for other inputs is
// set aside (everything is played again); a broken one is one line naming
// its file and line.
TEST(StatisticsCheckpoint, AKilledEvaluationResumesFromItsScoresWithTheSameBits) {
  TempDir dir("score_checkpoint");
  const PaperSettings settings =
      load_paper_settings(MICRO3D_TEST_CONFIG_DIR "/experiments/paper.yaml");
  PaperScale scale = find_paper_scale(settings, "quick");
  scale.random_chromosomes = 12, scale.random_scenarios = 2;
  const ExperimentSpec e = load_experiment(scale.experiment_file);
  const int scenarios = static_cast<int>(e.scenarios.size());
  const StatisticsOptions kept{false, dir.path()};
  auto played = [](const StageWork& w) { return w[Work::kRandomChromosomeSkirmishes]; };

  StageWork whole;
  const RandomChromosomeStats a =
      random_chromosome_stats(test::paper_config(), e, settings, scale, 2, whole, kept);
  EXPECT_EQ(played(whole), 12 * scenarios + 12 * 2);
  const fs::path training = dir / "scores-random-chromosomes-training.csv";
  ASSERT_TRUE(fs::exists(dir / "scores-random-chromosomes-random-2.csv"));
  std::vector<std::string> lines = lines_of(training);
  ASSERT_EQ(lines.size(), 4u + 12u);
  EXPECT_EQ(lines[0], "micro3d scores");
  EXPECT_EQ(lines[3], "index,damage_done,survival");

  // As a kill after five genomes leaves it.
  write_lines(training, std::vector<std::string>(lines.begin(), lines.begin() + 4 + 5));
  StageWork resumed;
  const RandomChromosomeStats b =
      random_chromosome_stats(test::paper_config(), e, settings, scale, 2, resumed, kept);
  EXPECT_EQ(played(resumed), 7 * scenarios);  // the random scenarios' file was whole
  expect_same_stats(a.training, b.training);
  expect_same_stats(a.random, b.random);

  // Another fingerprint: nothing of it is used.
  lines = lines_of(training);
  lines[1].back() = lines[1].back() == '0' ? '1' : '0';
  write_lines(training, lines);
  StageWork other;
  const RandomChromosomeStats c =
      random_chromosome_stats(test::paper_config(), e, settings, scale, 2, other, kept);
  EXPECT_EQ(played(other), 12 * scenarios);
  expect_same_stats(a.training, c.training);

  lines = lines_of(training);
  lines[7] = "3,half,0.5";
  write_lines(training, lines);
  StageWork broken;
  try {
    random_chromosome_stats(test::paper_config(), e, settings, scale, 2, broken, kept);
    ADD_FAILURE() << "a broken checkpoint was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(training.string() + ":8: "), std::string::npos)
        << error.what();
  }
}

// Saves between the first and the last genome wait for the interval; the
// last is always written.
TEST(StatisticsCheckpoint, SavesWaitForTheIntervalButNotTheLast) {
  TempDir dir("score_checkpoint_interval");
  const fs::path file = dir / "scores.csv";
  ScoreCheckpoint slow(file, 42, 3, 3600);
  const std::vector<double> scores{0.25, 1.0 / 3, 0.5, 0.75, 1.0, 0.0};
  slow.save(1, scores);
  EXPECT_FALSE(fs::exists(file));
  slow.save(3, scores);
  ASSERT_TRUE(fs::exists(file));
  std::vector<double> back(6, -1);
  ScoreCheckpoint again(file, 42, 3);
  EXPECT_EQ(again.restore(back, [](const std::string&) {}), 3u);
  for (std::size_t k = 0; k < back.size(); ++k)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[k]), std::bit_cast<std::uint64_t>(scores[k]));
  std::string told;
  ScoreCheckpoint fewer(file, 42, 2);
  EXPECT_EQ(fewer.restore(back, [&](const std::string& line) { told = line; }), 0u);
  EXPECT_NE(told.find(file.string()), std::string::npos);
}

// --- the stage rule ------------------------------------------------------

TEST(Stage, DoneWhenEveryOutputExistsAndNoneIsOlderThanAnInput) {
  TempDir dir("stage");
  const auto t = fs::file_time_type::clock::now() - 1h;
  const Stage s{StageKind::kFiles,
                "s",
                {dir / "in1", dir / "in2"},
                {dir / "out1", dir / "out2"},
                [](StageWork&) {}};
  touch(dir / "in1", t);
  touch(dir / "in2", t + 1s);
  EXPECT_FALSE(is_done(s));  // no outputs
  touch(dir / "out1", t + 2s);
  EXPECT_FALSE(is_done(s));  // one missing
  touch(dir / "out2", t + 1s);
  EXPECT_TRUE(is_done(s));  // as new as the newest input is new enough
  touch(dir / "out2", t + 500ms);
  EXPECT_FALSE(is_done(s));  // older than in2
  touch(dir / "out2", t + 3s);
  fs::remove(dir / "in2");
  EXPECT_FALSE(is_done(s));  // a missing input
  EXPECT_TRUE(is_done(Stage{StageKind::kFiles, "none", {}, {dir / "out1"}, [](StageWork&) {}}));
}

// An evolution run declares its last population as an input of its front and
// checkpoint: a checkpoint older than that population (a run killed between
// the two files) is one generation short, and the run is not done.
TEST(Stage, ACheckpointOlderThanTheLastPopulationIsNotDone) {
  TempDir dir("run");
  const auto t = fs::file_time_type::clock::now() - 1h;
  const Stage run{StageKind::kEvolution,
                  "run",
                  {dir / "e.yaml", dir / "gen-007.csv"},
                  {dir / "front.csv", dir / "checkpoint.json"},
                  [](StageWork&) {}};
  touch(dir / "e.yaml", t);
  touch(dir / "checkpoint.json", t + 1s);  // generation 6's
  touch(dir / "gen-007.csv", t + 2s);
  touch(dir / "front.csv", t + 2s);
  EXPECT_FALSE(is_done(run));
  touch(dir / "checkpoint.json", t + 2s);
  EXPECT_TRUE(is_done(run));
}

TEST(Stage, RunsItsWorkOnlyWhenNotDone) {
  TempDir dir("work");
  int runs = 0;
  const Stage s{StageKind::kFiles, "s", {}, {dir / "out"}, [&](StageWork&) {
                  ++runs;
                  std::ofstream(dir / "out") << "done";
                }};
  EXPECT_TRUE(run_stage(s));
  EXPECT_FALSE(run_stage(s));
  EXPECT_EQ(runs, 1);
}

// --- the timing record ---------------------------------------------------

// A stage that writes `out` and counts `n` replay skirmishes.
Stage counting_stage(const std::string& name, const fs::path& out, int n) {
  return {StageKind::kReplays, name, {}, {out}, [out, n](StageWork& work) {
            work[Work::kReplaySkirmishes] += n;
            work.evaluation_seconds += 0.25;
            std::ofstream(out) << "done";
          }};
}

TEST(StageLog, RecordsEachStagesWorkAndAResumedInvocationAppends) {
  TempDir dir("log");
  const auto start = std::chrono::steady_clock::now();
  {
    StageLog log(dir.path(), start);
    EXPECT_TRUE(log.run(counting_stage("a", dir / "a", 3)));
    EXPECT_TRUE(log.run(counting_stage("b", dir / "b", 4)));
  }
  const auto first = read_stage_log(dir / "stats" / "stages.json");
  ASSERT_EQ(first.size(), 1u);
  ASSERT_EQ(first[0].stages.size(), 2u);
  EXPECT_EQ(first[0].stages[0].name, "a");
  EXPECT_EQ(first[0].stages[0].kind, StageKind::kReplays);
  EXPECT_EQ(first[0].stages[0].status, StageStatus::kRan);
  EXPECT_EQ(first[0].stages[1].work[Work::kReplaySkirmishes], 4);
  EXPECT_DOUBLE_EQ(first[0].stages[1].work.evaluation_seconds, 0.25);

  // Resumed with b's output gone: a is skipped (done, no work), b runs again.
  fs::remove(dir / "b");
  {
    StageLog log(dir.path(), start);
    EXPECT_FALSE(log.run(counting_stage("a", dir / "a", 3)));
    EXPECT_TRUE(log.run(counting_stage("b", dir / "b", 4)));
    EXPECT_NE(stage_table(log.invocation()).find("replays         1    1"), std::string::npos)
        << stage_table(log.invocation());
  }
  // Run again with everything done: nothing is written.
  const std::string before = test::slurp(dir / "stats" / "stages.json");
  {
    StageLog log(dir.path(), start);
    // The report's total time: the invocations before this one, as recorded.
    const auto earlier = read_stage_log(dir / "stats" / "stages.json");
    ASSERT_EQ(earlier.size(), 2u);
    EXPECT_GT(earlier[1].seconds, 0);
    EXPECT_DOUBLE_EQ(log.earlier_seconds(), earlier[0].seconds + earlier[1].seconds);
    EXPECT_FALSE(log.run(counting_stage("a", dir / "a", 3)));
    EXPECT_FALSE(log.run(counting_stage("b", dir / "b", 4)));
  }
  EXPECT_EQ(test::slurp(dir / "stats" / "stages.json"), before);
  const auto both = read_stage_log(dir / "stats" / "stages.json");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].stages[0].status, StageStatus::kRan);  // the first one kept as it was
  EXPECT_EQ(both[1].stages[0].status, StageStatus::kDone);
  EXPECT_EQ(both[1].stages[0].seconds, 0);
  EXPECT_EQ(both[1].stages[0].work[Work::kReplaySkirmishes], 0);
  const auto totals = stage_totals(both);
  ASSERT_EQ(totals.size(), 2u);
  EXPECT_EQ(totals[0].ran, 1);
  EXPECT_EQ(totals[0].work[Work::kReplaySkirmishes], 3);
  EXPECT_EQ(totals[1].ran, 2);
  EXPECT_EQ(totals[1].work[Work::kReplaySkirmishes], 8);
  // The file reads back to what was written.
  EXPECT_EQ(stage_log_json(both), test::slurp(dir / "stats" / "stages.json"));
}

TEST(StageLog, AStageThatThrowsIsRecordedAsStopped) {
  TempDir dir("log");
  StageLog log(dir.path(), std::chrono::steady_clock::now());
  const Stage failing{StageKind::kEvolution, "run", {}, {dir / "never"}, [](StageWork& work) {
                        work[Work::kEvolutionSkirmishes] = 7;
                        throw std::runtime_error("interrupted");
                      }};
  EXPECT_THROW(log.run(failing), std::runtime_error);
  const auto read = read_stage_log(dir / "stats" / "stages.json");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].stages.at(0).status, StageStatus::kStopped);
  EXPECT_EQ(read[0].stages.at(0).work[Work::kEvolutionSkirmishes], 7);
}

// A stage's CPU seconds count its own threads' work and that of the
// programs it waits for (the renderer), and not its waiting; a file from a
// micro3d older than the key reads with them absent, shown as "-".
TEST(StageLog, CpuSecondsCountTheStagesWorkAndItsChildrenNotItsWaiting) {
  TempDir dir("log");
  StageLog log(dir.path(), std::chrono::steady_clock::now());
  auto thread_cpu = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const Stage busy{StageKind::kStatistics, "busy", {}, {dir / "busy"}, [&](StageWork&) {
                     const double from = thread_cpu();
                     volatile double x = 0;
                     while (thread_cpu() - from < 0.3) x = x + 1;
                     std::ofstream(dir / "busy") << "done";
                   }};
  const Stage child{StageKind::kVideo, "child", {}, {dir / "child"}, [&](StageWork&) {
                      ASSERT_EQ(std::system("python3 -c 'import time\nwhile time.process_time() "
                                            "< 0.3: pass'"),
                                0);
                      std::ofstream(dir / "child") << "done";
                    }};
  const Stage idle{StageKind::kFiles, "idle", {}, {dir / "idle"}, [&](StageWork&) {
                     std::this_thread::sleep_for(std::chrono::milliseconds(300));
                     std::ofstream(dir / "idle") << "done";
                   }};
  ASSERT_TRUE(log.run(busy));
  ASSERT_TRUE(log.run(child));
  ASSERT_TRUE(log.run(idle));
  const auto read = read_stage_log(dir / "stats" / "stages.json");
  ASSERT_EQ(read.size(), 1u);
  const auto& s = read[0].stages;
  ASSERT_TRUE(s.at(0).cpu_seconds && s.at(1).cpu_seconds && s.at(2).cpu_seconds);
  EXPECT_GE(*s[0].cpu_seconds, 0.299);
  EXPECT_GE(*s[1].cpu_seconds, 0.299);
  EXPECT_LT(*s[2].cpu_seconds, 0.1);
  EXPECT_GE(s[2].seconds, 0.299);
  const std::string table = stage_table(read[0]);
  EXPECT_NE(table.find("cores"), std::string::npos) << table;
  EXPECT_NE(table.find("0.0"), std::string::npos) << table;  // the idle stage's cores

  // Without the key (an older file): absent, and the table says "-".
  fs::create_directories(dir / "old" / "stats");
  std::ofstream(dir / "old" / "stats" / "stages.json")
      << R"({"invocations":[{"seconds":1,"stages":[{"name":"a","kind":"files","status":"ran",)"
         R"("seconds":1,"evaluation_seconds":0,"work":{}}]}]})";
  const auto old = read_stage_log(dir / "old" / "stats" / "stages.json");
  EXPECT_FALSE(old.at(0).stages.at(0).cpu_seconds);
  EXPECT_FALSE(stage_totals(old).at(0).cpu_seconds);
  EXPECT_NE(stage_table(old[0]).find("    -  "), std::string::npos) << stage_table(old[0]);
}

TEST(StageLog, ABrokenFileIsNamed) {
  TempDir dir("log");
  fs::create_directories(dir / "stats");
  std::ofstream(dir / "stats" / "stages.json")
      << R"({"invocations":[{"seconds":1,"stages":[{"name":"a","kind":"dance","status":"ran",)"
         R"("seconds":1,"evaluation_seconds":0,"work":{}}]}]})";
  try {
    StageLog log(dir.path(), std::chrono::steady_clock::now());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stages.json: \"kind\": 'dance' is none of evolution"),
              std::string::npos)
        << e.what();
  }
}

// --- which replay gets a video -------------------------------------------

ReplayFacts facts(std::uint64_t member, const std::string& role, const std::string& label,
                  double action) {
  return {"g/" + role + "_" + label + ".m3r", role, label, member, action};
}

// The arms race records one replay per run of reel generations whose
// champions are the same two chromosomes (they would play the same game):
// named for the run's first generation, spanning to its last, so the last
// generation is never lost and no game is shown twice.
TEST(ArmsRace, ConsecutiveGenerationsWithTheSameChampionsShareOneReplay) {
  // Champion pairs by generation: 0 a, 1 b, 2 c, 3 c (the full-scale run's
  // generations 2 and 3), 4 b.
  const std::vector<char> pair{'a', 'b', 'c', 'c', 'b'};
  auto same = [&](int x, int y) { return pair[x] == pair[y]; };
  using Runs = std::vector<std::pair<int, int>>;
  EXPECT_EQ(distinct_pairings({0, 1, 2, 3, 4}, same), (Runs{{0, 0}, {1, 1}, {2, 3}, {4, 4}}));
  // Only neighbours merge: b at 1 and at 4 are two moments of the race.
  EXPECT_EQ(distinct_pairings({0, 2, 3}, same), (Runs{{0, 0}, {2, 3}}));
  EXPECT_EQ(distinct_pairings({2, 3}, same), (Runs{{2, 3}}));
  EXPECT_EQ(distinct_pairings({0}, same), (Runs{{0, 0}}));
  EXPECT_EQ(distinct_pairings({}, same), Runs{});
  EXPECT_EQ(reel_generations(4, 2), (std::vector<int>{0, 2, 4}));
}

TEST(VideoChoice, EachMemberOnItsLiveliestScenarioFirstOfEquals) {
  const std::vector<ReplayFacts> replays{facts(7, "most-survival", "a", 0.2),
                                         facts(7, "most-survival", "b", 0.9),
                                         facts(7, "most-survival", "c", 0.9),
                                         facts(3, "knee", "a", 0.5),
                                         facts(3, "knee", "b", 0.5),
                                         facts(3, "knee", "c", 0.1),
                                         facts(9, "most-damage-done", "a", 0.0),
                                         facts(9, "most-damage-done", "b", 0.0)};
  const std::vector<VideoChoice> v = member_videos("vultures", replays);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].replay, "g/most-survival_b.m3r");
  EXPECT_EQ(v[0].video, "vultures-most-survival-b.mp4");
  EXPECT_EQ(v[0].what, "member 7, most survival, b");
  EXPECT_EQ(v[0].figure, "vultures-most-survival-b-paths.svg");  // beside its video
  EXPECT_EQ(v[1].replay, "g/knee_a.m3r");
  EXPECT_EQ(v[2].replay, "g/most-damage-done_a.m3r");
  // A member is a run of consecutive replays of one id and role.
  EXPECT_EQ(member_videos("z", {facts(1, "x", "a", 0), facts(1, "y", "a", 0)}).size(), 2u);
  EXPECT_TRUE(member_videos("z", {}).empty());
}

TEST(VideoChoice, CompareTakesTheScenarioWithTheMostActionTogether) {
  const CompareChoice c = compare_choice({facts(1, "r", "a", 0.9), facts(1, "r", "b", 0.5),
                                          facts(2, "s", "a", 0.1), facts(2, "s", "b", 0.6)});
  EXPECT_EQ(c.scenario_label, "b");  // 1.1 against 1.0
  EXPECT_EQ(c.replays, (std::vector<std::string>{"g/r_b.m3r", "g/s_b.m3r"}));
  // Equal sums: the scenario seen first.
  EXPECT_EQ(compare_choice({facts(1, "r", "b", 0.5), facts(1, "r", "a", 0.5)}).scenario_label, "b");
  EXPECT_EQ(compare_choice({facts(1, "r", "a", 0.5)}).replays.size(), 1u);
}

// --- finding micro3d-render ----------------------------------------------

void write_program(const fs::path& p, bool executable = true) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "#!/bin/sh\n";
  ::chmod(p.c_str(), executable ? 0755 : 0644);
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FindRenderer, GivenPathOrNameInPath) {
  TempDir dir("renderer");
  write_program(dir / "bin/micro3d-render");
  write_program(dir / "bin/plain-file", false);
  const std::string given = (dir / "bin/micro3d-render").string();
  EXPECT_EQ(find_renderer(given), given);
  EXPECT_NE(what_of([&] { find_renderer((dir / "bin/plain-file").string()); }).find("--render"),
            std::string::npos);
  EXPECT_NE(what_of([&] {
              find_renderer((dir / "nowhere/micro3d-render").string());
            }).find("--no-videos"),
            std::string::npos);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", ("/no/such/dir:" + (dir / "bin").string()).c_str(), 1);
  EXPECT_EQ(find_renderer("micro3d-render"), given);
  EXPECT_NE(what_of([] { find_renderer("plain-file"); }).find("no such executable"),
            std::string::npos);
  ::setenv("PATH", saved.c_str(), 1);
}

TEST(FindRenderer, NextToTheProgramOrInTheBuildTree) {
  TempDir dir("beside");
  write_program(dir / "install/bin/micro3d-render");
  EXPECT_EQ(find_renderer("", (dir / "install/bin").string()),
            (dir / "install/bin/micro3d-render").string());
  write_program(dir / "build/render/micro3d-render");
  fs::create_directories(dir / "build/app");
  EXPECT_EQ(find_renderer("", (dir / "build/app").string()),
            (dir / "build/render/micro3d-render").string());
  fs::create_directories(dir / "empty/app");
  const std::string none = what_of([&] { find_renderer("", (dir / "empty/app").string()); });
  EXPECT_NE(none.find("neither next to"), std::string::npos) << none;
  EXPECT_NE(none.find("--render PATH"), std::string::npos) << none;
}

TEST(FindRenderer, VideoSizesAndTheCommandLine) {
  for (const char* ok : {"", "16x16", "1280x720", "7680x4320"})
    EXPECT_NO_THROW(check_video_size(ok)) << ok;
  for (const char* bad : {"100", "15x16", "17x16", "7682x4320", "wide"})
    EXPECT_THROW(check_video_size(bad), InputError) << bad;
  EXPECT_EQ(
      render_command("r", {"reel", {"a.json"}, "o.mp4"}, 4, ""),
      (std::vector<std::string>{"r", "reel", "a.json", "-o", "o.mp4", "--quiet", "--speed", "4"}));
  EXPECT_EQ(render_command("r", {"reel", {"a.json"}, "o.mp4", {"v1.mp4", "v2.mp4"}}, 4, ""),
            (std::vector<std::string>{"r", "reel", "a.json", "-o", "o.mp4", "--quiet", "--speed",
                                      "4", "--clips", "v1.mp4", "v2.mp4"}));
  EXPECT_EQ(render_command("r", {"compare", {"a", "b"}, "c.mp4"}, 10.5, "128x72"),
            (std::vector<std::string>{"r", "compare", "a", "b", "-o", "c.mp4", "--quiet", "--speed",
                                      "10.5", "--size", "128x72"}));
}

// --- generated experiment files ------------------------------------------

TEST(StageExperiment, ReadsBackAsTheBaseExperimentAgainstTheMember) {
  const ExperimentSpec base = load_experiment(MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml");
  Individual m;
  m.id = 57;
  m.objectives = {0.5125, 0.8333};
  for (int k = 0; k < kChromosomeBits; ++k) m.genome.push_back(k % 3 == 0);
  const std::string description = "FZealots against " + member_text(m, "runs/x/front.csv");
  EXPECT_EQ(member_text(m, "runs/x/front.csv"),
            "member 57 of runs/x/front.csv (its damage done 0.512, survival 0.833)");
  TempDir dir("stage-experiment");
  std::ofstream(dir / "e.yaml") << stage_experiment_yaml(base, "paper-zealots", description, 1, m,
                                                         member_label(m, "runs/x/front.csv"));
  const ExperimentSpec e = load_experiment((dir / "e.yaml").string());
  EXPECT_EQ(e.name, "paper-zealots");
  EXPECT_EQ(e.description, description);
  EXPECT_EQ(e.evolving_side, 1);
  EXPECT_EQ(e.fixed.kind, FixedController::Kind::kChromosome);
  EXPECT_EQ(e.fixed.label, "member 57 of x");
  ASSERT_EQ(e.fixed.bits.size(), static_cast<std::size_t>(kChromosomeBits));
  for (int k = 0; k < kChromosomeBits; ++k) EXPECT_EQ(e.fixed.bits[k], k % 3 == 0 ? '1' : '0');
  EXPECT_EQ(e.scenarios, base.scenarios);
  EXPECT_EQ(e.placements, base.placements);
  EXPECT_EQ(e.placement_seed, base.placement_seed);
  EXPECT_EQ(e.tick_limit, base.tick_limit);
  EXPECT_EQ(e.population, base.population);
  EXPECT_EQ(e.generations, base.generations);
  EXPECT_EQ(e.crossover_probability, base.crossover_probability);
  EXPECT_EQ(e.mutation_probability, base.mutation_probability);
  m.genome.pop_back();
  EXPECT_THROW(stage_experiment_yaml(base, "x", "y", 1, m, "z"), InputError);
}

}  // namespace
}  // namespace micro3d
