#include "experiment/recording_member.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>

#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "recorder/replay_recorder.hpp"
#include "replays/member_replay.hpp"
#include "replays/member_role.hpp"
#include "replays/replay_error.hpp"
#include "replays/replay_reader.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Seeds of `--scenarios random:N` come from this stream of the run's seed,
// apart from the placement streams of evolution (micro_problem.cpp).
constexpr std::uint64_t kRandomScenarioStream = 1u << 20;

// N of "random:N", or 0 when it is not a whole number.
int random_count(const std::string& spec) {
  try {
    std::size_t used = 0;
    const int n = std::stoi(spec.substr(7), &used);
    return used == spec.size() - 7 ? n : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

// True when `path` is a complete replay of member `m` on `s` (a replay is
// written atomically, so one that opens is whole).
bool is_replay_of(const fs::path& path, const ChosenMember& m, const ScenarioChoice& s) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const replay::ReplayReader reader(path.string());
    const replay::Metadata& meta = reader.metadata();
    return meta.member.present && meta.member.id == m.member->id && meta.scenario == s.scenario &&
           meta.seed == s.seed;
  } catch (const replay::ReplayError&) {
    return false;
  }
}

// "evolved member 83 (knee)", "evolved member 12 (most damage, knee)": short
// enough for a HUD line; a member chosen by its id has no role to tell.
std::string member_label(const ChosenMember& m) {
  const std::string label = "evolved member " + std::to_string(m.member->id);
  const std::string words = replay::role_words(m.role);
  return words.empty() ? label : label + " (" + words + ")";
}

// Both sides' controllers: the member on the evolving side, the experiment's
// fixed controller on the other.
std::array<ControllerSource, kSideCount> controllers_of(const MemberRecording& r,
                                                        const ChosenMember& m) {
  const int bits = MicroProblem(*r.spec).genome_bits();
  if (static_cast<int>(m.member->genome.size()) != bits)
    throw InputError(r.origin + ": member " + std::to_string(m.member->id) + " is not a " +
                     std::to_string(bits) + "-bit chromosome");
  std::array<ControllerSource, kSideCount> controllers;
  controllers[r.spec->evolving_side] =
      chromosome_source(bits_to_string(m.member->genome), member_label(m));
  controllers[1 - r.spec->evolving_side] = r.fixed;
  return controllers;
}

// Plays member `m` on `s` into `path`, the replay naming the member.
Outcome record_one(const MemberRecording& r, const ChosenMember& m, const ScenarioChoice& s,
                   const std::array<ControllerSource, kSideCount>& controllers,
                   const fs::path& path) {
  const SkirmishSetup setup =
      setup_from_config(*r.sim, s.scenario, s.seed, r.spec->model.world.tick_limit, controllers);
  replay::Metadata meta = metadata_of(setup);
  meta.member = {true,
                 r.origin,
                 m.role,
                 m.member->id,
                 m.member->objectives[0],
                 m.member->objectives[1],
                 m.front_index,
                 r.front_size,
                 r.spec->evolving_side};
  const PreparedSkirmish p = prepare(setup, r.sim->dir);
  ReplayRecorder recorder(path.string(), meta);
  return run_skirmish(p.model, p.scenario, p.seed, &recorder);
}

void report_progress(const MemberRecording& r, int done, int total, const fs::path& path,
                     const Outcome& o) {
  const int side = r.spec->evolving_side;
  const SideObjectives obj = objectives_of(o, side);
  const std::string label = replay::behaviour_label(path.string(), side);
  char line[512];
  std::snprintf(line, sizeof line, "[%d/%d] %s: %d ticks, damage done %.3f, survival %.3f, %s",
                done, total, path.filename().c_str(), o.ticks, obj.damage_done, obj.survival,
                label.c_str());
  r.progress(line);
}

// The folder, created, and writable: checked before the first skirmish.
void prepare_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out.string() + ": cannot create the directory: " + ec.message());
  if (::access(out.c_str(), W_OK) != 0)
    throw InputError(out.string() + ": the directory is not writable");
}

}  // namespace

std::vector<ScenarioChoice> choose_scenarios(const std::string& spec, const MicroProblem& problem,
                                             int generation, std::uint64_t run_seed) {
  std::vector<ScenarioChoice> out;
  if (spec == "training") {
    const auto& scenarios = problem.spec().scenarios;
    for (int s = 0; s < static_cast<int>(scenarios.size()); ++s)
      out.push_back({scenarios[s].name, scenarios[s].name, problem.placement_seed(s, generation)});
    return out;
  }
  if (spec.rfind("random:", 0) == 0) {
    const int n = random_count(spec);
    if (n < 1 || n > 10000)
      throw InputError("--scenarios: '" + spec + "': N must be a whole number from 1 to 10000");
    for (int k = 0; k < n; ++k) {
      char label[32];
      std::snprintf(label, sizeof label, "random-%02d", k + 1);
      out.push_back({"random", label, derive_seed(run_seed, kRandomScenarioStream + k)});
    }
    return out;
  }
  throw InputError("--scenarios: '" + spec + "': expected training or random:N");
}

MemberRecording recording_of(const RecordableRun& run, const std::vector<Individual>& front,
                             const std::vector<std::string>& members, const std::string& scenarios,
                             const std::string& origin, const std::string& out) {
  const MicroProblem problem(run.spec);
  MemberRecording r;
  r.sim = &run.sim;
  r.spec = &run.spec;
  r.fixed = fixed_source(run.sim, run.experiment);
  r.origin = origin;
  r.experiment = run.experiment.name;
  r.front_size = static_cast<int>(front.size());
  r.members = choose_members(front, members);
  r.scenarios = choose_scenarios(scenarios, problem, run.generation, run.seed);
  r.out = out;
  return r;
}

std::string replay_name(const ChosenMember& m, const ScenarioChoice& s) {
  char name[256];
  std::snprintf(name, sizeof name, "%s_id%llu_dd%.3f_sv%.3f_%s.m3r", m.role.c_str(),
                static_cast<unsigned long long>(m.member->id), m.member->objectives[0],
                m.member->objectives[1], s.label.c_str());
  return name;
}

RecordingResult record_members(const MemberRecording& r) {
  for (const auto& s : r.scenarios) find_scenario(*r.sim, s.scenario);
  const fs::path out(r.out);
  prepare_folder(out);
  RecordingResult result;
  result.index.title = r.experiment;
  int done = 0;
  const int total = static_cast<int>(r.members.size() * r.scenarios.size());
  for (const ChosenMember& m : r.members) {
    const auto controllers = controllers_of(r, m);
    for (const ScenarioChoice& s : r.scenarios) {
      ++done;
      const std::string name = replay_name(m, s);
      const fs::path path = out / name;
      if (!r.keep_existing || !is_replay_of(path, m, s)) {
        const Outcome o = record_one(r, m, s, controllers, path);
        ++result.recorded;
        if (r.progress) report_progress(r, done, total, path, o);
      }
      result.index.replays.push_back({name, r.spec->evolving_side, s.label});
    }
  }
  replay::write_replay_index((out / "index.json").string(), result.index);
  return result;
}

}  // namespace micro3d
