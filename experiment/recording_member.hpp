#pragma once
// Recording chosen members of a front as replays, listed in index.json
// (replays/replay_index.hpp), which micro3d-render's reel reads: shared by
// `micro3d record` and the replays of `micro3d experiment paper`.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiment/recording_run.hpp"
#include "loaders/sim_config.hpp"
#include "micro/front_selection.hpp"
#include "micro/micro_problem.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "replays/replay_index.hpp"

namespace micro3d {

struct ScenarioChoice {
  std::string scenario;  // name in scenarios.yaml
  std::string label;     // in file names: the name, or "random-03"
  std::uint64_t seed = 0;
};

// `spec`: "training" (the problem's scenarios with their placements in
// `generation`) or "random:N" (N placements of the 'random' scenario from a
// stream of `run_seed`). Throws InputError for anything else.
std::vector<ScenarioChoice> choose_scenarios(const std::string& spec, const MicroProblem& problem,
                                             int generation, std::uint64_t run_seed);

struct MemberRecording {
  const SimConfig* sim = nullptr;
  const MicroProblemSpec* spec = nullptr;  // the model (tick limit) and the evolving side
  ControllerSource fixed;                  // the other side's controller
  std::string origin;                      // where the front came from: each replay's member.run
  std::string experiment;                  // the index's title
  int front_size = 0;
  std::vector<ChosenMember> members;
  std::vector<ScenarioChoice> scenarios;
  std::string out;             // the directory (created if missing)
  bool keep_existing = false;  // a replay of the same member, scenario and seed is kept
  // Called after each replay recorded (not for one kept) with
  // "[k/n] NAME: T ticks, damage done D, survival S, LABEL".
  std::function<void(const std::string&)> progress;
};

// A recording of `members` of `front` (which must outlive it) as `run` played
// them: its configuration, fixed controller, and the placements `scenarios`
// (a choose_scenarios spec) name; into `out`. Callers add keep_existing and
// progress as they need.
MemberRecording recording_of(const RecordableRun& run, const std::vector<Individual>& front,
                             const std::vector<std::string>& members, const std::string& scenarios,
                             const std::string& origin, const std::string& out);

struct RecordingResult {
  replay::ReplayIndex index;  // members in front order, then scenarios
  int recorded = 0;           // newly recorded (the rest were kept)
};

// The name of member `m`'s replay on `s`, e.g. knee_id69_dd0.035_sv0.556_vulture-cloud.m3r.
std::string replay_name(const ChosenMember& m, const ScenarioChoice& s);

// Records every member on every scenario into `r.out`, then writes
// r.out/index.json (last: a killed recording leaves no index).
RecordingResult record_members(const MemberRecording& r);

}  // namespace micro3d
