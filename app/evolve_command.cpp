#include "app/evolve_command.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "evolve/evolution_run.hpp"
#include "evolve/experiment_setup.hpp"
#include "evolve/parallel.hpp"
#include "evolve/run_files.hpp"
#include "evolve/run_yaml.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct EvolveOptions {
  std::string config_dir, experiment, out;
  std::uint64_t seed = 1;
  bool seed_given = false;
  int generations = 0;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
};

int run_evolve(EvolveOptions opt) {
  const SimConfig sim = load_sim_config(resolve_config_dir(opt.config_dir));
  const ExperimentSpec experiment = load_experiment(opt.experiment);
  const fs::path dir(opt.out);
  const std::string run_file = (dir / "run.yaml").string();
  const bool has_run = fs::exists(run_file);

  StoredRun stored;
  if (opt.resume) {
    if (!has_run) throw InputError(opt.out + ": no run to resume (no run.yaml)");
    stored = read_stored_run(run_file);
    if (opt.seed_given && opt.seed != stored.seed)
      throw InputError(opt.out + ": the run has seed " + std::to_string(stored.seed) + ", not " +
                       std::to_string(opt.seed));
    opt.seed = stored.seed;
  } else if (has_run) {
    throw InputError(opt.out +
                     ": already holds a run (continue it with --resume, or choose another --out)");
  } else if (fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir))) {
    throw InputError(opt.out + ": exists and is not an empty directory");
  }

  const int threads = opt.threads > 0 ? opt.threads : default_thread_count();
  const MicroProblemSpec spec = make_problem_spec(sim, experiment, opt.seed, threads);
  const std::string config = effective_config_yaml(sim, experiment, spec);
  if (opt.resume && comparable_config(YAML::Load(config), run_file) != stored.config) {
    throw InputError(opt.out +
                     ": the run was made with a different configuration (experiment, GA "
                     "settings or simulator files differ); it cannot be resumed with this one");
  }
  const int generations = opt.generations > 0 ? opt.generations : experiment.generations;

  if (!has_run) {
    // Only now that every input checked out, so a failed start leaves nothing.
    std::error_code ec;
    fs::create_directories(dir / "population", ec);
    if (ec) throw InputError(opt.out + ": cannot create the run directory: " + ec.message());
  }
  MicroProblem problem(spec);
  RunSettings settings;
  settings.dir = opt.out;
  settings.generations = generations;
  settings.resume = opt.resume;
  settings.run_yaml = run_yaml_text(config, opt.seed, generations, opt.experiment, sim.dir);
  settings.ga = {experiment.population, experiment.crossover_probability,
                 experiment.mutation_probability};
  settings.seed = opt.seed;
  settings.progress = !opt.quiet;
  const RunResult result = run_evolution(problem, settings);
  if (result == RunResult::kInterrupted) {
    std::fprintf(
        stderr, "micro3d: interrupted; %s holds a consistent checkpoint (continue with --resume)\n",
        opt.out.c_str());
    return 130;
  }
  if (!opt.quiet)
    std::fprintf(stderr, "micro3d: run complete in %s (front.csv, generations.csv)\n",
                 opt.out.c_str());
  return kExitOk;
}

}  // namespace

void register_evolve_command(CLI::App& parent) {
  auto opt = std::make_shared<EvolveOptions>();
  CLI::App* cmd =
      parent.add_subcommand("evolve", "Run NSGA-II on the micro problem of an experiment file");
  cmd->add_option("--config", opt->experiment, "Experiment file (configs/experiments/*.yaml)")
      ->required();
  cmd->add_option("--out", opt->out, "Run directory (created; must be new unless --resume)")
      ->required();
  cmd->add_option(
         "--seed", opt->seed,
         "Seed of the run (placements and the GA); default 1, or the run's own with --resume")
      ->check(seed_validator())
      ->each([opt](const std::string&) { opt->seed_given = true; });
  cmd->add_option("--generations", opt->generations,
                  "Generations in all, generation 0 included (default: the experiment's); "
                  "with --resume, extends a finished run")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", opt->threads, "Evaluation threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", opt->resume, "Continue the run in --out from its last checkpoint");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  add_config_dir_option(*cmd, opt->config_dir);
  cmd->callback([opt] {
    const int code = run_evolve(*opt);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace micro3d
