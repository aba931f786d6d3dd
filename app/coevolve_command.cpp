#include "app/coevolve_command.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "evolve/coevolution_run.hpp"
#include "evolve/coevolution_setup.hpp"
#include "evolve/parallel.hpp"
#include "evolve/run_yaml.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct CoevolveOptions {
  std::string config_dir, experiment, out;
  std::uint64_t seed = 1;
  bool seed_given = false;
  int generations = 0;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
};

int run_coevolve(CoevolveOptions opt) {
  const SimConfig sim = load_sim_config(resolve_config_dir(opt.config_dir));
  const CoevolutionSpec spec = load_coevolution(opt.experiment);
  const fs::path dir(opt.out);
  const std::string run_file = (dir / "run.yaml").string();
  const bool has_run = fs::exists(run_file);

  StoredRun stored;
  if (opt.resume) {
    if (!has_run) throw InputError(opt.out + ": no run to resume (no run.yaml)");
    stored = read_stored_run(run_file, kCoevolutionBlocks);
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
  const MicroGameSpec game_spec = make_game_spec(sim, spec, opt.seed, threads);
  const std::string config = coevolution_config_yaml(sim, spec, game_spec);
  if (opt.resume &&
      comparable_config(YAML::Load(config), run_file, kCoevolutionBlocks) != stored.config) {
    throw InputError(opt.out +
                     ": the run was made with a different configuration (scenarios, opponents, "
                     "populations or simulator files differ); it cannot be resumed with this one");
  }
  const int generations = opt.generations > 0 ? opt.generations : spec.generations;
  if (!has_run) {
    // Only now that every input checked out, so a failed start leaves nothing.
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(opt.out + ": cannot create the run directory: " + ec.message());
  }
  MicroGame game(game_spec);
  CoevolutionRunSettings settings;
  settings.dir = opt.out;
  settings.generations = generations;
  settings.resume = opt.resume;
  settings.run_yaml = run_yaml_text(config, opt.seed, generations, opt.experiment, sim.dir);
  settings.coevolution = coevolution_settings(spec);
  settings.seed = opt.seed;
  settings.progress = !opt.quiet;
  const RunResult result = run_coevolution(game, settings);
  if (result == RunResult::kInterrupted) {
    std::fprintf(
        stderr, "micro3d: interrupted; %s holds a consistent checkpoint (continue with --resume)\n",
        opt.out.c_str());
    return 130;
  }
  if (!opt.quiet)
    std::fprintf(stderr,
                 "micro3d: co-evolution complete in %s (player/, opponent/, champions.csv; "
                 "measures: micro3d coevolve-measures --run %s)\n",
                 opt.out.c_str(), opt.out.c_str());
  return kExitOk;
}

}  // namespace

void register_coevolve_command(CLI::App& parent) {
  auto opt = std::make_shared<CoevolveOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "coevolve",
      "Co-evolve both sides' micro: two NSGA-II populations, each scored against opponents from "
      "the other (shared sampling and a hall of fame)");
  cmd->add_option("--config", opt->experiment,
                  "Co-evolution experiment file (configs/experiments/coevolution.yaml)")
      ->required();
  cmd->add_option("--out", opt->out, "Run directory (created; must be new unless --resume)")
      ->required();
  cmd->add_option("--seed", opt->seed,
                  "Seed of the run (placements unless shared, both GAs, the opponents); default "
                  "1, or the run's own with --resume")
      ->check(seed_validator())
      ->each([opt](const std::string&) { opt->seed_given = true; });
  cmd->add_option("--generations", opt->generations,
                  "Generations in all, generation 0 included (default: the experiment's); "
                  "with --resume, extends a finished run")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", opt->threads, "Skirmish threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", opt->resume, "Continue the run in --out from its last checkpoint");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  add_config_dir_option(*cmd, opt->config_dir);
  cmd->callback([opt] {
    const int code = run_coevolve(*opt);
    if (code != kExitOk) throw CLI::RuntimeError(code);
  });
}

}  // namespace micro3d
