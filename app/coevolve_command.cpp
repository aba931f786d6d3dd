#include "app/coevolve_command.hpp"

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "app/run_command.hpp"
#include "micro/coevolution_setup.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/run_yaml.hpp"
#include "rundir/coevolution_run.hpp"

namespace micro3d {
namespace {

int run_coevolve(RunOptions opt) {
  const SimConfig sim = load_sim_config(resolve_config_dir(opt.config_dir));
  const CoevolutionSpec spec = load_coevolution(opt.experiment);
  const RunDirectory dir = check_run_directory(opt, kCoevolutionBlocks);
  const MicroGameSpec game_spec = make_game_spec(sim, spec, opt.seed, run_threads(opt));
  const std::string config = coevolution_config_yaml(sim, spec, game_spec);
  require_same_configuration(opt, dir, config, kCoevolutionBlocks);
  const int generations = run_generations(opt, spec.generations);
  create_run_directory(opt, dir);

  const std::unique_ptr<MicroGame> game = make_micro_game(sim, game_spec);
  CoevolutionRunSettings settings;
  settings.dir = opt.out;
  settings.generations = generations;
  settings.resume = opt.resume;
  settings.run_yaml = run_yaml_text(config, opt.seed, generations, opt.experiment, sim.dir);
  settings.coevolution = coevolution_settings(spec);
  settings.seed = opt.seed;
  settings.progress = !opt.quiet;
  return run_exit_code(run_coevolution(*game, settings), opt,
                       "co-evolution complete in " + opt.out +
                           " (player/, opponent/, champions.csv; measures: micro3d "
                           "coevolve-measures --run " +
                           opt.out + ")");
}

}  // namespace

void register_coevolve_command(CLI::App& parent) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "coevolve",
      "Co-evolve both sides' micro: two NSGA-II populations, each scored against opponents from "
      "the other (shared sampling and a hall of fame)");
  add_run_options(*cmd, opt,
                  {"Co-evolution experiment file (configs/experiments/coevolution.yaml)",
                   "Seed of the run (placements unless shared, both GAs, the opponents); default "
                   "1, or the run's own with --resume",
                   "Skirmish threads (default: all cores; under mpirun, each worker rank's)"});
  cmd->footer(
      "Under mpirun, rank 0 runs the co-evolution and writes every file, and the other "
      "ranks play the games: the same bytes as one process (docs/CLUSTER.md).");
  cmd->callback([opt] {
    const int code = run_coevolve(*opt);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace micro3d
