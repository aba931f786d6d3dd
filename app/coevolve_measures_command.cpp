#include "app/coevolve_measures_command.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "micro/coevolution_setup.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/run_yaml.hpp"
#include "nsga2/coevolution_measures.hpp"
#include "nsga2/parallel.hpp"
#include "rundir/coevolution_run.hpp"
#include "rundir/measures_csv.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct MeasuresOptions {
  std::string run, config_dir;
  int every = 1;
  int threads = 0;
  bool quiet = false;
};

// Every `every`-th generation's champion, and the last one.
std::vector<Champion> every_nth(const std::vector<Champion>& all, int every) {
  std::vector<Champion> kept;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k].generation % every == 0 || k + 1 == all.size()) kept.push_back(all[k]);
  return kept;
}

int run_measures(const MeasuresOptions& opt) {
  const fs::path run(opt.run);
  const std::string run_file = (run / "run.yaml").string();
  if (!fs::exists(run_file)) throw InputError(opt.run + ": not a co-evolution run (no run.yaml)");
  const StoredRun stored = read_stored_run(run_file, kCoevolutionBlocks);
  const SimConfig sim =
      load_sim_config(opt.config_dir.empty() ? stored.config_dir : opt.config_dir);
  const CoevolutionSpec spec = load_coevolution(stored.experiment_file);
  const int threads = opt.threads > 0 ? opt.threads : default_thread_count();
  const MicroGameSpec game_spec = make_game_spec(sim, spec, stored.seed, threads);
  require_same_run_config(opt.run, stored, coevolution_config_yaml(sim, spec, game_spec),
                          kCoevolutionBlocks, "its champions cannot be replayed faithfully");
  const std::unique_ptr<MicroGame> game_ptr = make_micro_game(sim, game_spec);
  MicroGame& game = *game_ptr;
  const StoredCoevolution co = read_stored_coevolution(opt.run, game);
  const std::vector<Champion> side0 = every_nth(co.champions[0], opt.every);
  const std::vector<Champion> side1 = every_nth(co.champions[1], opt.every);
  const std::vector<std::string> names = game.objective_names();
  // Outputs checked before the games are played.
  require_writable_location((run / "ciao.csv").string());
  const std::vector<ChampionGame> games = champion_games(game, side0, side1, co.generation);
  const std::vector<MasterScore> scores = master_tournament(games);
  write_file_atomically((run / "ciao.csv").string(), ciao_csv(games, names));
  write_file_atomically((run / "master_tournament.csv").string(),
                        master_tournament_csv(scores, names));
  if (!opt.quiet)
    std::fprintf(stderr,
                 "micro3d: %zu x %zu champions (generations 0..%d) played; %s/ciao.csv, "
                 "%s/master_tournament.csv\n",
                 side0.size(), side1.size(), co.generation, opt.run.c_str(), opt.run.c_str());
  return kExitOk;
}

}  // namespace

void register_coevolve_measures_command(CLI::App& parent) {
  auto opt = std::make_shared<MeasuresOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "coevolve-measures",
      "Play a co-evolution run's champions against each other: RUN/ciao.csv (every champion "
      "against every other side's) and RUN/master_tournament.csv");
  cmd->add_option("--run", opt->run, "Co-evolution run directory (written by micro3d coevolve)")
      ->required();
  cmd->add_option("--every", opt->every,
                  "Use the champions of every N-th generation (and the last)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--threads", opt->threads, "Skirmish threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--quiet", opt->quiet, "No summary on stderr");
  cmd->add_option("--config-dir", opt->config_dir,
                  "configs/ to use instead of the run's own (must be identical to it)");
  cmd->callback([opt] { run_measures(*opt); });
}

}  // namespace micro3d
