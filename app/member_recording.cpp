#include "app/member_recording.hpp"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "evolve/experiment_setup.hpp"
#include "evolve/run_files.hpp"
#include "evolve/run_yaml.hpp"
#include "recorder/replay_recorder.hpp"
#include "replays/behaviour.hpp"
#include "replays/replay_error.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Seeds of `--scenarios random:N` come from this stream of the run's seed,
// apart from the placement streams of evolution (micro_problem.cpp).
constexpr std::uint64_t kRandomScenarioStream = 1u << 20;

// What index.json says of one replay, with the facts needed to say it.
struct Entry {
  RecordedReplay replay;
  nlohmann::json json;
};

Entry entry_of(const MemberRecording& r, const ChosenMember& m, const ScenarioChoice& s,
               const std::string& name, const Outcome& o, const std::string& label,
               std::uint64_t bytes) {
  const SideObjectives obj = objectives_of(o, r.spec->evolving_side);
  Entry e;
  e.replay = {name,         m.role,          s.scenario,   s.label,
              m.member->id, obj.damage_done, obj.survival, o.ticks};
  e.json = {{"file", name},
            {"member", m.member->id},
            {"role", m.role},
            {"front_index", m.front_index},
            {"member_damage_done", m.member->objectives[0]},
            {"member_survival", m.member->objectives[1]},
            {"scenario", s.scenario},
            {"scenario_label", s.label},
            {"seed", s.seed},
            {"ticks", o.ticks},
            {"damage_done", obj.damage_done},
            {"survival", obj.survival},
            {"label", label},
            {"bytes", bytes}};
  return e;
}

// The outcome a replay file holds, when it is a complete replay of member
// `m` on `s`; false when it is missing, damaged or of something else.
bool read_existing(const fs::path& path, const ChosenMember& m, const ScenarioChoice& s,
                   int evolving, Outcome& o, std::string& label, std::uint64_t& bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const replay::Replay rp = replay::load_replay(path.string());
    if (!rp.meta.member.present || rp.meta.member.id != m.member->id ||
        rp.meta.scenario != s.scenario || rp.meta.seed != s.seed)
      return false;
    o.ticks = rp.summary.ticks;
    for (int side = 0; side < kSideCount; ++side) {
      o.alive[side] = rp.summary.alive[side];
      o.damage_dealt[side] = rp.summary.damage_dealt[side];
      o.total_hp[side] = rp.summary.total_hp[side];
    }
    o.winner = rp.summary.winner;
    o.damage_done = rp.summary.damage_done;
    o.survival = rp.summary.survival;
    label = replay::analyse_behaviour(rp).sides[evolving].label;
    bytes = fs::file_size(path);
    return true;
  } catch (const replay::ReplayError&) {
    return false;
  }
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
    int n = 0;
    try {
      std::size_t used = 0;
      n = std::stoi(spec.substr(7), &used);
      if (used != spec.size() - 7) n = 0;
    } catch (const std::exception&) {
      n = 0;
    }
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

ControllerSource fixed_source(const SimConfig& sim, const ExperimentSpec& e) {
  switch (e.fixed.kind) {
    case FixedController::Kind::kParams:
      return params_source(e.fixed.path);
    case FixedController::Kind::kChromosome:
      return chromosome_source(e.fixed.bits);
    case FixedController::Kind::kFront:
      return chromosome_source(to_string(front_member_chromosome(e.fixed.path, e.fixed.member)));
    case FixedController::Kind::kBaseline:
      break;
  }
  return baseline_source(sim);
}

RecordableRun load_recordable_run(const std::string& run_dir, const std::string& config_dir) {
  const fs::path run(run_dir);
  const StoredRun stored = read_stored_run((run / "run.yaml").string());
  RecordableRun r;
  r.sim = load_sim_config(config_dir.empty() ? stored.config_dir : config_dir);
  r.experiment = load_experiment(stored.experiment_file);
  r.spec = make_problem_spec(r.sim, r.experiment, stored.seed, 1);
  if (comparable_config(YAML::Load(effective_config_yaml(r.sim, r.experiment, r.spec)),
                        run_dir + "/run.yaml") != stored.config)
    throw InputError(run_dir +
                     ": the experiment, GA settings or simulator files changed since the run; "
                     "its members cannot be replayed faithfully");
  const MicroProblem problem(r.spec);
  const Checkpoint checkpoint = read_checkpoint((run / "checkpoint.json").string(),
                                                problem.genome_bits(), problem.objective_count());
  r.seed = stored.seed;
  r.generation = checkpoint.snapshot.generation;
  r.front = read_population_csv((run / "front.csv").string(), problem.objective_names());
  return r;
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
  r.seed = run.seed;
  r.generation = run.generation;
  r.scenarios_spec = scenarios;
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
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out.string() + ": cannot create the directory: " + ec.message());
  require_writable_location((out / "index.json").string());

  const int evolving = r.spec->evolving_side;
  nlohmann::json index;
  index["run"] = r.origin;
  index["experiment"] = r.experiment;
  index["seed"] = r.seed;
  index["generation"] = r.generation;
  index["evolving_side"] = evolving == 0 ? "player" : "opponent";
  index["scenarios"] = r.scenarios_spec;
  index["replays"] = nlohmann::json::array();
  RecordingResult result;
  int done = 0;
  const int total = static_cast<int>(r.members.size() * r.scenarios.size());
  for (const ChosenMember& m : r.members) {
    Chromosome c{};
    std::copy(m.member->genome.begin(), m.member->genome.end(), c.begin());
    std::array<ControllerSource, kSideCount> controllers;
    controllers[evolving] = chromosome_source(to_string(c));
    controllers[1 - evolving] = r.fixed;
    for (const ScenarioChoice& s : r.scenarios) {
      ++done;
      const std::string name = replay_name(m, s);
      const fs::path path = out / name;
      Outcome o;
      std::string label;
      std::uint64_t bytes = 0;
      if (!r.keep_existing || !read_existing(path, m, s, evolving, o, label, bytes)) {
        const SkirmishSetup setup = setup_from_config(*r.sim, s.scenario, s.seed,
                                                      r.spec->model.world.tick_limit, controllers);
        replay::Metadata meta = metadata_of(setup);
        meta.member = {true,
                       r.origin,
                       m.role,
                       m.member->id,
                       m.member->objectives[0],
                       m.member->objectives[1],
                       m.front_index,
                       r.front_size};
        const PreparedSkirmish p = prepare(setup, r.sim->dir);
        ReplayRecorder recorder(path.string(), meta);
        o = run_skirmish(p.model, p.scenario, p.seed, &recorder);
        label = replay::analyse_behaviour(replay::load_replay(path.string())).sides[evolving].label;
        bytes = recorder.bytes_written();
        ++result.recorded;
        if (r.progress) {
          const SideObjectives obj = objectives_of(o, evolving);
          char line[512];
          std::snprintf(line, sizeof line,
                        "[%d/%d] %s: %d ticks, damage done %.3f, survival %.3f, %s", done, total,
                        name.c_str(), o.ticks, obj.damage_done, obj.survival, label.c_str());
          r.progress(line);
        }
      }
      Entry e = entry_of(r, m, s, name, o, label, bytes);
      index["replays"].push_back(std::move(e.json));
      result.replays.push_back(std::move(e.replay));
    }
  }
  write_file_if_changed((out / "index.json").string(), index.dump(2) + "\n");
  return result;
}

}  // namespace micro3d
