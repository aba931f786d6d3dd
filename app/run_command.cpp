#include "app/run_command.hpp"

#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "nsga2/parallel.hpp"

namespace micro3d {

namespace fs = std::filesystem;

void add_run_options(CLI::App& cmd, const std::shared_ptr<RunOptions>& opt,
                     const RunOptionHelp& help) {
  cmd.add_option("--config", opt->experiment, help.config)->required();
  cmd.add_option("--out", opt->out, "Run directory (created; must be new unless --resume)")
      ->required();
  cmd.add_option("--seed", opt->seed, help.seed)
      ->check(seed_validator())
      ->each([opt](const std::string&) { opt->seed_given = true; });
  cmd.add_option("--generations", opt->generations,
                 "Generations in all, generation 0 included (default: the experiment's); "
                 "with --resume, extends a finished run")
      ->check(CLI::Range(1, 1000000));
  cmd.add_option("--threads", opt->threads, help.threads)->check(CLI::Range(1, 4096));
  cmd.add_flag("--resume", opt->resume, "Continue the run in --out from its last checkpoint");
  cmd.add_flag("--quiet", opt->quiet, "No progress on stderr");
  add_config_dir_option(cmd, opt->config_dir);
}

RunDirectory check_run_directory(RunOptions& opt, const std::vector<std::string>& blocks) {
  const fs::path dir(opt.out);
  RunDirectory d;
  d.run_file = (dir / "run.yaml").string();
  d.exists = fs::exists(d.run_file);
  if (opt.resume) {
    if (!d.exists) throw InputError(opt.out + ": no run to resume (no run.yaml)");
    d.stored = read_stored_run(d.run_file, blocks);
    if (opt.seed_given && opt.seed != d.stored.seed)
      throw InputError(opt.out + ": the run has seed " + std::to_string(d.stored.seed) + ", not " +
                       std::to_string(opt.seed));
    opt.seed = d.stored.seed;
  } else if (d.exists) {
    throw InputError(opt.out +
                     ": already holds a run (continue it with --resume, or choose another --out)");
  } else if (fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir))) {
    throw InputError(opt.out + ": exists and is not an empty directory");
  }
  return d;
}

void require_same_configuration(const RunOptions& opt, const RunDirectory& dir,
                                const std::string& config, const std::vector<std::string>& blocks) {
  if (opt.resume)
    require_same_run_config(opt.out, dir.stored, config, blocks,
                            "it cannot be resumed with this one");
}

int run_threads(const RunOptions& opt) {
  return opt.threads > 0 ? opt.threads : default_thread_count();
}

int run_generations(const RunOptions& opt, int experiment_generations) {
  return opt.generations > 0 ? opt.generations : experiment_generations;
}

void create_run_directory(const RunOptions& opt, const RunDirectory& dir) {
  if (dir.exists) return;
  std::error_code ec;
  fs::create_directories(fs::path(opt.out), ec);
  if (ec) throw InputError(opt.out + ": cannot create the run directory: " + ec.message());
}

int run_exit_code(RunResult result, const RunOptions& opt, const std::string& complete) {
  if (result == RunResult::kInterrupted) {
    std::fprintf(
        stderr, "micro3d: interrupted; %s holds a consistent checkpoint (continue with --resume)\n",
        opt.out.c_str());
    return kExitInterrupted;
  }
  if (!opt.quiet) std::fprintf(stderr, "micro3d: %s\n", complete.c_str());
  return kExitOk;
}

}  // namespace micro3d
