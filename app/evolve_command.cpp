#include "app/evolve_command.hpp"

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "app/run_command.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "micro/run_yaml.hpp"
#include "rundir/evolution_run.hpp"

namespace micro3d {
namespace {

int run_evolve(RunOptions opt) {
  const SimConfig sim = load_sim_config(resolve_config_dir(opt.config_dir));
  const ExperimentSpec experiment = load_experiment(opt.experiment);
  const RunDirectory dir = check_run_directory(opt, kEvolutionBlocks);
  const MicroProblemSpec spec = make_problem_spec(sim, experiment, opt.seed, run_threads(opt));
  const std::string config = effective_config_yaml(sim, experiment, spec);
  require_same_configuration(opt, dir, config, kEvolutionBlocks);
  const int generations = run_generations(opt, experiment.generations);
  create_run_directory(opt, dir);

  const std::unique_ptr<MicroProblem> problem = make_micro_problem(sim, spec);
  RunSettings settings;
  settings.dir = opt.out;
  settings.generations = generations;
  settings.resume = opt.resume;
  settings.run_yaml = run_yaml_text(config, opt.seed, generations, opt.experiment, sim.dir);
  settings.ga = {experiment.population, experiment.crossover_probability,
                 experiment.mutation_probability};
  settings.seed = opt.seed;
  settings.progress = !opt.quiet;
  return run_exit_code(run_evolution(*problem, settings), opt,
                       "run complete in " + opt.out + " (front.csv, generations.csv)");
}

}  // namespace

void register_evolve_command(CLI::App& parent) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd =
      parent.add_subcommand("evolve", "Run NSGA-II on the micro problem of an experiment file");
  add_run_options(
      *cmd, opt,
      {"Experiment file (configs/experiments/*.yaml)",
       "Seed of the run (placements and the GA); default 1, or the run's own with --resume",
       "Evaluation threads (default: all cores; under mpirun, each worker rank's)"});
  cmd->footer(
      "Under mpirun, rank 0 runs NSGA-II and writes every file, and the other ranks play "
      "the skirmishes: the same bytes as one process (docs/CLUSTER.md).");
  cmd->callback([opt] {
    const int code = run_evolve(*opt);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace micro3d
