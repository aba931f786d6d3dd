#include "app/record_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/cli_support.hpp"
#include "evolve/experiment_setup.hpp"
#include "evolve/front_selection.hpp"
#include "evolve/run_files.hpp"
#include "evolve/run_yaml.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "replays/behaviour.hpp"
#include "replays/replay_reader.hpp"
#include "sim/input_error.hpp"
#include "sim/rng.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Seeds of `--scenarios random:N` come from this stream of the run's seed,
// apart from the placement streams of evolution (micro_problem.cpp).
constexpr std::uint64_t kRandomScenarioStream = 1u << 20;

struct RecordOptions {
  std::string run, out, config_dir;
  std::vector<std::string> members{"extremes", "knee"};
  std::string scenarios = "training";
  bool quiet = false;
};

struct ScenarioChoice {
  std::string scenario;  // name in scenarios.yaml
  std::string label;     // in file names: the name, or "random-03"
  std::uint64_t seed = 0;
};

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

std::string replay_name(const ChosenMember& m, const ScenarioChoice& s) {
  char name[256];
  std::snprintf(name, sizeof name, "%s_id%llu_dd%.3f_sv%.3f_%s.m3r", m.role.c_str(),
                static_cast<unsigned long long>(m.member->id), m.member->objectives[0],
                m.member->objectives[1], s.label.c_str());
  return name;
}

int run_record(const RecordOptions& opt) {
  const fs::path run(opt.run);
  const StoredRun stored = read_stored_run((run / "run.yaml").string());
  const SimConfig sim =
      load_sim_config(opt.config_dir.empty() ? stored.config_dir : opt.config_dir);
  const ExperimentSpec experiment = load_experiment(stored.experiment_file);
  const MicroProblemSpec spec = make_problem_spec(sim, experiment, stored.seed, 1);
  if (comparable_config(YAML::Load(effective_config_yaml(sim, experiment, spec)),
                        opt.run + "/run.yaml") != stored.config)
    throw InputError(opt.run +
                     ": the experiment, GA settings or simulator files changed since the run; "
                     "its members cannot be replayed faithfully");
  const MicroProblem problem(spec);
  const Checkpoint checkpoint = read_checkpoint((run / "checkpoint.json").string(),
                                                problem.genome_bits(), problem.objective_count());
  const int generation = checkpoint.snapshot.generation;
  const std::vector<Individual> front =
      read_population_csv((run / "front.csv").string(), problem.objective_names());
  const std::vector<ChosenMember> members = choose_members(front, opt.members);
  const std::vector<ScenarioChoice> scenarios =
      choose_scenarios(opt.scenarios, problem, generation, stored.seed);
  for (const auto& s : scenarios) find_scenario(sim, s.scenario);

  const fs::path out = opt.out.empty() ? run / "replays" : fs::path(opt.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out.string() + ": cannot create the directory: " + ec.message());
  require_writable_location((out / "index.json").string());

  const int evolving = spec.evolving_side;
  const ControllerSource fixed = fixed_source(sim, experiment);
  nlohmann::json index;
  index["run"] = opt.run;
  index["experiment"] = experiment.name;
  index["seed"] = stored.seed;
  index["generation"] = generation;
  index["evolving_side"] = evolving == 0 ? "player" : "opponent";
  index["scenarios"] = opt.scenarios;
  index["replays"] = nlohmann::json::array();
  int done = 0;
  const int total = static_cast<int>(members.size() * scenarios.size());
  for (const ChosenMember& m : members) {
    Chromosome c{};
    std::copy(m.member->genome.begin(), m.member->genome.end(), c.begin());
    std::array<ControllerSource, kSideCount> controllers;
    controllers[evolving] = chromosome_source(to_string(c));
    controllers[1 - evolving] = fixed;
    for (const ScenarioChoice& s : scenarios) {
      const SkirmishSetup setup =
          setup_from_config(sim, s.scenario, s.seed, spec.model.world.tick_limit, controllers);
      replay::Metadata meta = metadata_of(setup);
      meta.member = {true,
                     opt.run,
                     m.role,
                     m.member->id,
                     m.member->objectives[0],
                     m.member->objectives[1],
                     m.front_index,
                     static_cast<int>(front.size())};
      const std::string name = replay_name(m, s);
      const PreparedSkirmish p = prepare(setup, sim.dir);
      ReplayRecorder recorder((out / name).string(), meta);
      const Outcome o = run_skirmish(p.model, p.scenario, p.seed, &recorder);
      const SideObjectives obj = objectives_of(o, evolving);
      const replay::Behaviour behaviour =
          replay::analyse_behaviour(replay::load_replay((out / name).string()));
      index["replays"].push_back({{"file", name},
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
                                  {"label", behaviour.sides[evolving].label},
                                  {"bytes", recorder.bytes_written()}});
      ++done;
      if (!opt.quiet)
        std::fprintf(stderr, "[%d/%d] %s: %d ticks, damage done %.3f, survival %.3f, %s\n", done,
                     total, name.c_str(), o.ticks, obj.damage_done, obj.survival,
                     behaviour.sides[evolving].label.c_str());
    }
  }
  write_file_atomic((out / "index.json").string(), index.dump(2) + "\n");
  if (!opt.quiet)
    std::fprintf(stderr, "micro3d: %d replays and index.json in %s\n", total, out.c_str());
  return kExitOk;
}

}  // namespace

void register_record_command(CLI::App& parent) {
  auto opt = std::make_shared<RecordOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "record", "Record replays of chosen members of an evolution run's front, with an index");
  cmd->add_option("--run", opt->run, "Run directory (written by micro3d evolve)")->required();
  cmd->add_option("--members", opt->members,
                  "Which members: extremes, knee, all and/or member ids (default: extremes knee)");
  cmd->add_option("--scenarios", opt->scenarios,
                  "training (the run's scenarios and placements of its last generation) or "
                  "random:N (N placements of the 'random' scenario)")
      ->capture_default_str();
  cmd->add_option("--out", opt->out,
                  "Directory for the replays and index.json (default: RUN/replays)");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  cmd->add_option("--config-dir", opt->config_dir,
                  "configs/ to use instead of the run's own (must be identical to it)");
  cmd->callback([opt] { run_record(*opt); });
}

}  // namespace micro3d
