#pragma once
// What `evolve` and `coevolve` share: their options (--config, --out,
// --seed, --generations, --threads, --resume, --quiet, --config-dir), the
// rules of a run directory (new and empty, or resumed with its own seed and
// an unchanged configuration), run.yaml's text and the exit after a run.
// Each command keeps only what differs: its experiment file, its spec and
// its run driver.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "micro/run_yaml.hpp"
#include "rundir/evolution_run.hpp"

namespace CLI {
class App;
}

namespace micro3d {

struct RunOptions {
  std::string config_dir, experiment, out;
  std::uint64_t seed = 1;
  bool seed_given = false;
  int generations = 0;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
};

struct RunOptionHelp {
  std::string config;   // --config
  std::string seed;     // --seed
  std::string threads;  // --threads
};
void add_run_options(CLI::App& cmd, const std::shared_ptr<RunOptions>& opt,
                     const RunOptionHelp& help);

// A run directory about to be used, after check_run_directory.
struct RunDirectory {
  std::string run_file;  // DIR/run.yaml
  bool exists = false;   // run.yaml was there
  StoredRun stored;      // when resuming
};

// Checks --out against --resume (run.yaml's configuration blocks are
// `blocks`) and, when resuming, takes the run's seed into opt.seed. Throws
// InputError with one line.
RunDirectory check_run_directory(RunOptions& opt, const std::vector<std::string>& blocks);

// Throws InputError unless a resumed run's stored configuration is
// `config` (the effective configuration YAML), naming the first key that
// differs (micro/run_yaml.hpp's require_same_run_config).
void require_same_configuration(const RunOptions& opt, const RunDirectory& dir,
                                const std::string& config, const std::vector<std::string>& blocks);

// The thread count: --threads, else every core.
int run_threads(const RunOptions& opt);
// Generations: --generations, else the experiment's.
int run_generations(const RunOptions& opt, int experiment_generations);

// Creates DIR for a new run (its folders come with the run driver,
// rundir/run_lifecycle.hpp), only once
// every input checked out so that a failed start leaves nothing.
void create_run_directory(const RunOptions& opt, const RunDirectory& dir);

// The exit code after a run: 130 with the interrupted message, or 0 with
// `complete` (unless --quiet).
int run_exit_code(RunResult result, const RunOptions& opt, const std::string& complete);

}  // namespace micro3d
