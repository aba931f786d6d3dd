#pragma once
// Recording chosen members of a front as replays, with the index.json that
// micro3d-render's reel reads: shared by `micro3d record` and the video
// stage of `micro3d experiment paper`.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evolve/front_selection.hpp"
#include "evolve/micro_problem.hpp"
#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"
#include "recorder/skirmish_inputs.hpp"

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

// The controller of the side that does not evolve, as the experiment says.
ControllerSource fixed_source(const SimConfig& sim, const ExperimentSpec& e);

// An evolution run directory read back for recording: its configuration
// (checked to be the one the run was made with), problem and final front.
struct RecordableRun {
  SimConfig sim;
  ExperimentSpec experiment;
  MicroProblemSpec spec;
  std::uint64_t seed = 0;
  int generation = 0;  // the checkpoint's, i.e. the front's
  std::vector<Individual> front;
};

// `config_dir` empty: the run's own. Throws InputError naming the run.
RecordableRun load_recordable_run(const std::string& run, const std::string& config_dir);

struct MemberRecording {
  const SimConfig* sim = nullptr;
  const MicroProblemSpec* spec = nullptr;  // the model (tick limit) and the evolving side
  ControllerSource fixed;                  // the other side's controller
  std::string origin;                      // where the front came from: index "run", member.run
  std::string experiment;
  std::uint64_t seed = 0;
  int generation = 0;
  std::string scenarios_spec;  // index "scenarios"
  int front_size = 0;
  std::vector<ChosenMember> members;
  std::vector<ScenarioChoice> scenarios;
  std::string out;             // the directory (created if missing)
  bool keep_existing = false;  // a replay already at its path is read, not recorded again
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

// One replay of the index (index.json's "replays" entries).
struct RecordedReplay {
  std::string file;  // name inside the directory
  std::string role, scenario, scenario_label;
  std::uint64_t member = 0;
  double damage_done = 0, survival = 0;  // this skirmish, from the evolving side's view
  int ticks = 0;
};

struct RecordingResult {
  std::vector<RecordedReplay> replays;  // members in front order, then scenarios
  int recorded = 0;                     // newly recorded (the rest were kept)
};

// The name of member `m`'s replay on `s`, e.g. knee_id69_dd0.035_sv0.556_vulture-cloud.m3r.
std::string replay_name(const ChosenMember& m, const ScenarioChoice& s);

// Records every member on every scenario into `r.out` and writes
// r.out/index.json (left untouched when it already says the same).
RecordingResult record_members(const MemberRecording& r);

}  // namespace micro3d
