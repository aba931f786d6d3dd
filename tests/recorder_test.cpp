// The recorder (simulator to replay) and verification by re-simulation.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "base/input_error.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/replay_verify.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "replays/replay_reader.hpp"
#include "replays/replay_writer.hpp"
#include "sim/chromosome.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("micro3d_rec_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

ControllerSource kiting_source() {
  return params_source(test::paper_config().dir + "/controllers/kiting.yaml");
}

SkirmishSetup setup_for(const std::string& scenario, std::uint64_t seed, int ticks,
                        const ControllerSource& player) {
  const SimConfig& c = test::paper_config();
  return setup_from_config(c, scenario, seed, ticks, {player, baseline_source(c)});
}

// Records `setup` to `path` while keeping every state the simulator had.
struct Capture : SkirmishObserver {
  ReplayRecorder* recorder = nullptr;
  std::vector<SkirmishState> states;
  void on_start(const SkirmishModel& m, const SkirmishState& s) override {
    states.push_back(s);
    recorder->on_start(m, s);
  }
  void on_tick(const SkirmishModel& m, const SkirmishState& s) override {
    states.push_back(s);
    recorder->on_tick(m, s);
  }
  void on_end(const SkirmishModel& m, const SkirmishState& s, const Outcome& o) override {
    recorder->on_end(m, s, o);
  }
};

Outcome record(const SkirmishSetup& setup, const std::string& path, Capture* capture = nullptr) {
  const PreparedSkirmish p = prepare(setup, "test");
  ReplayRecorder recorder(path, metadata_of(setup));
  if (!capture) return run_skirmish(p.model, p.scenario, p.seed, &recorder);
  capture->recorder = &recorder;
  return run_skirmish(p.model, p.scenario, p.seed, capture);
}

TEST(Recorder, ReplayHoldsWhatTheSimulatorDidWithinTheGrid) {
  const std::string path = temp_path("capture.m3r");
  Capture capture;
  const Outcome o = record(setup_for("vulture-cloud", 5, 600, kiting_source()), path, &capture);
  const replay::Replay r = replay::load_replay(path);
  fs::remove(path);
  ASSERT_EQ(r.frames.size(), capture.states.size());
  EXPECT_EQ(r.summary.ticks, o.ticks);
  EXPECT_EQ(r.summary.damage_done, o.damage_done);
  EXPECT_EQ(r.summary.survival, o.survival);
  EXPECT_EQ(r.meta.scenario, "vulture-cloud");
  EXPECT_EQ(r.meta.tick_limit, 600);
  EXPECT_EQ(r.meta.types[0].name, "FVulture");
  EXPECT_EQ(r.meta.sides[0].controller, "params");
  EXPECT_EQ(r.meta.sides[1].controller, "baseline");
  int shots = 0;
  double worst = 0;
  for (std::size_t t = 0; t < r.frames.size(); ++t) {
    const SkirmishState& s = capture.states[t];
    const replay::Frame& f = r.frames[t];
    shots += t > 0 ? static_cast<int>(s.shots.size()) : 0;
    for (int i = 0; i < s.unit_count; ++i) {
      EXPECT_EQ(f.alive[i], s.alive[i]);
      if (!s.alive[i]) continue;
      worst = std::max({worst, std::fabs(f.px[i] - s.px[i]), std::fabs(f.py[i] - s.py[i]),
                        std::fabs(f.pz[i] - s.pz[i])});
      EXPECT_NEAR(f.hp[i], s.hp[i], 1.0 / 512);
      EXPECT_NEAR(f.vx[i], s.vx[i], 1.0 / 128);
    }
  }
  EXPECT_LE(worst, 0.01);  // the bound; the grid gives 1/512
  EXPECT_LE(worst, 1.0 / 512);
  EXPECT_EQ(static_cast<int>(r.shots.size()), shots);
  EXPECT_GT(shots, 10);
}

TEST(Recorder, VerifyPassesOnFreshRecordings) {
  for (const char* scenario : {"clump-vs-clump", "zealot-cloud", "vulture-cloud", "random"}) {
    const std::string path = temp_path(std::string(scenario) + ".m3r");
    record(setup_for(scenario, 3, 400, kiting_source()), path);
    const VerifyResult v = verify_replay(path);
    EXPECT_TRUE(v.matches) << scenario << ": " << v.difference;
    EXPECT_EQ(v.frames_checked, replay::ReplayReader(path).frame_count());
    fs::remove(path);
  }
}

TEST(Recorder, VerifyFindsAModifiedTick) {
  const std::string path = temp_path("modified.m3r");
  record(setup_for("vulture-cloud", 2, 300, kiting_source()), path);
  replay::Replay r = replay::load_replay(path);
  r.frames[50].py[1] += 0.25;
  replay::save_replay(path, r);
  VerifyResult v = verify_replay(path);
  EXPECT_FALSE(v.matches);
  EXPECT_NE(v.difference.find("tick 50, unit 1: y"), std::string::npos) << v.difference;

  r = replay::load_replay(path);
  r.frames[50].py[1] -= 0.25;
  ASSERT_FALSE(r.shots.empty());
  r.shots.erase(r.shots.begin());
  replay::save_replay(path, r);
  v = verify_replay(path);
  EXPECT_FALSE(v.matches);
  EXPECT_NE(v.difference.find("lacks the shot"), std::string::npos) << v.difference;
  fs::remove(path);
}

TEST(Recorder, VerifyFindsDifferentInputs) {
  const std::string path = temp_path("inputs.m3r");
  record(setup_for("clump-vs-clump", 2, 300, kiting_source()), path);
  replay::Replay r = replay::load_replay(path);
  r.meta.sides[0].controller_text = test::paper_config().baseline_text;
  replay::save_replay(path, r);
  EXPECT_FALSE(verify_replay(path).matches);
  r.meta.inputs.clear();
  replay::save_replay(path, r);
  EXPECT_THROW(verify_replay(path), InputError);
  fs::remove(path);
}

TEST(Recorder, RecordingTheSameSkirmishTwiceGivesTheSameBytes) {
  const std::string a = temp_path("same_a.m3r"), b = temp_path("same_b.m3r");
  record(setup_for("clump-vs-clump", 9, 500, kiting_source()), a);
  record(setup_for("clump-vs-clump", 9, 500, kiting_source()), b);
  std::ifstream ia(a, std::ios::binary), ib(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(ia)), std::istreambuf_iterator<char>());
  const std::string sb((std::istreambuf_iterator<char>(ib)), std::istreambuf_iterator<char>());
  EXPECT_GT(sa.size(), 10000u);
  EXPECT_EQ(sa, sb);
  fs::remove(a);
  fs::remove(b);
}

TEST(Recorder, SetupSurvivesTheMetadata) {
  const SkirmishSetup a =
      setup_for("zealot-cloud", 77, 123, chromosome_source(std::string(226, '1')));
  const SkirmishSetup b = setup_of(metadata_of(a), "x.m3r");
  EXPECT_EQ(b.world_text, a.world_text);
  EXPECT_EQ(b.units_text, a.units_text);
  EXPECT_EQ(b.scenarios_text, a.scenarios_text);
  EXPECT_EQ(b.scenario, "zealot-cloud");
  EXPECT_EQ(b.seed, 77u);
  EXPECT_EQ(b.controllers[0].kind, ControllerKind::kChromosome);
  EXPECT_EQ(b.controllers[0].text, a.controllers[0].text);
  EXPECT_EQ(b.controllers[1].text, a.controllers[1].text);
}

// Bytes per unit-tick on average over a profile's paper skirmishes (its
// training scenarios at the full tick limit, with hand-written, random and
// baseline controllers against the baseline).
double bytes_per_unit_tick(const SimConfig& c, const char* name) {
  std::mt19937_64 rng(11);
  std::vector<ControllerSource> players = {params_source(c.dir + "/controllers/kiting.yaml"),
                                           baseline_source(c)};
  for (int k = 0; k < 3; ++k) {
    std::string bits(226, '0');
    for (char& b : bits) b = rng() & 1 ? '1' : '0';
    players.push_back(chromosome_source(bits));
  }
  std::uint64_t bytes = 0, unit_ticks = 0;
  const std::string path = temp_path("size.m3r");
  for (const auto& player : players) {
    for (const char* scenario : {"clump-vs-clump", "zealot-cloud", "vulture-cloud"}) {
      record(setup_from_config(c, scenario, 1, 0, {player, baseline_source(c)}), path);
      replay::ReplayReader reader(path);
      bytes += reader.file_size();
      unit_ticks +=
          static_cast<std::uint64_t>(reader.frame_count()) * reader.metadata().units.size();
    }
  }
  fs::remove(path);
  const double per_unit_tick = static_cast<double>(bytes) / unit_ticks;
  std::printf("%s: %.2f bytes per unit-tick (%llu bytes, %llu unit-ticks)\n", name, per_unit_tick,
              static_cast<unsigned long long>(bytes), static_cast<unsigned long long>(unit_ticks));
  return per_unit_tick;
}

// The format was asked for 16 and achieves 3.18 since version 3 (3.32 with
// version 2's positions; the predictors leave most residuals zero); the
// bound of 3.5 keeps that, so a predictor that stops predicting fails here.
TEST(Recorder, PaperSkirmishesTakeAtMostThreeAndAHalfBytesPerUnitTick) {
  EXPECT_LE(bytes_per_unit_tick(test::paper_config(), "paper skirmishes"), 3.5);
}

// The same under the shipped default (configs/: FastEcslent's vertical
// physics), whose altitude moves at the climb rate (0.2 a tick, a phase the
// position grid cannot hold): 3.36 since version 3's tracked positions,
// 3.61 with version 2's last + D(v).
TEST(Recorder, DefaultSkirmishesTakeAtMostThreeAndAHalfBytesPerUnitTick) {
  const SimConfig& shipped = test::default_config();
  ASSERT_EQ(shipped.world.motion.vertical_law, MotionRules::VerticalLaw::kAltitudeTarget);
  EXPECT_LE(bytes_per_unit_tick(shipped, "default skirmishes"), 3.5);
}

}  // namespace
}  // namespace micro3d

namespace micro3d {
namespace {

TEST(ControllerKindNames, RoundTripAndAnUnknownNameNamesTheFile) {
  for (const ControllerKind k :
       {ControllerKind::kChromosome, ControllerKind::kParams, ControllerKind::kBaseline})
    EXPECT_EQ(controller_kind_of(controller_kind_name(k), "r.m3r"), k);
  try {
    controller_kind_of("neat", "r.m3r");
    FAIL() << "accepted an unknown kind";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.m3r: unknown controller kind 'neat'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace micro3d
