// A replay's summary read back as the simulator's outcome (recorder/
// outcome_of), and the replay library's per-side objectives equal to the
// simulator's, for both sides: the renderer and the experiment read a
// skirmish's objectives from replays alone.
#include <gtest/gtest.h>

#include <filesystem>

#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "recorder/state_frame.hpp"
#include "replays/member_replay.hpp"
#include "replays/replay_reader.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

TEST(RecorderOutcome, TheReplayHoldsTheOutcomeAndBothSidesObjectives) {
  const SimConfig& c = test::paper_config();
  const ControllerSource kiting = params_source(c.dir + "/controllers/kiting.yaml");
  for (const char* scenario : {"vulture-cloud", "clump-vs-clump"}) {
    const SkirmishSetup setup =
        setup_from_config(c, scenario, 3, 400, {kiting, baseline_source(c)});
    const std::string path = test::temp_path("outcome.m3r");
    const PreparedSkirmish p = prepare(setup, "test");
    ReplayRecorder recorder(path, metadata_of(setup));
    const Outcome o = run_skirmish(p.model, p.scenario, p.seed, &recorder);
    const replay::ReplayReader reader(path);
    const Outcome back = outcome_of(reader.metadata(), reader.summary());
    EXPECT_EQ(back.ticks, o.ticks);
    EXPECT_EQ(back.units, o.units);
    EXPECT_EQ(back.alive, o.alive);
    EXPECT_EQ(back.damage_dealt, o.damage_dealt);
    EXPECT_EQ(back.total_hp, o.total_hp);
    EXPECT_EQ(back.winner, o.winner);
    EXPECT_EQ(back.damage_done, o.damage_done);
    EXPECT_EQ(back.survival, o.survival);
    for (int side = 0; side < kSideCount; ++side) {
      const SideObjectives sim = objectives_of(o, side);
      const replay::SideResult rep = replay::side_result(reader.summary(), side);
      EXPECT_EQ(rep.damage_done, sim.damage_done) << scenario << " side " << side;
      EXPECT_EQ(rep.survival, sim.survival) << scenario << " side " << side;
    }
    EXPECT_GT(o.damage_dealt[0] + o.damage_dealt[1], 0) << scenario;  // something happened
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace micro3d
