// micro3d: the simulator and evolution command line. Each subcommand lives in
// its own *_command.cpp; this file only dispatches and maps errors to exit
// codes. Under mpirun every rank but 0 becomes a worker before any option is
// parsed (cluster/session.hpp), and rank 0 runs the command unchanged.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "app/coevolve_command.hpp"
#include "app/coevolve_measures_command.hpp"
#include "app/evaluate_command.hpp"
#include "app/evolve_command.hpp"
#include "app/experiment_command.hpp"
#include "app/gallery_command.hpp"
#include "app/nsga2_bench_command.hpp"
#include "app/plot_command.hpp"
#include "app/record_command.hpp"
#include "app/replay_command.hpp"
#include "app/simulate_command.hpp"
#include "app/sweep_command.hpp"
#include "base/input_error.hpp"
#include "cluster/session.hpp"
#include "replays/replay_error.hpp"
#include "rundir/interrupt.hpp"

namespace {

int run_command(int argc, char** argv) {
  CLI::App app{"micro3d: multi-objective evolution of 3D RTS micro (Louis and Liu)"};
  app.set_version_flag("--version", "micro3d " MICRO3D_VERSION);
  app.require_subcommand(1);
  micro3d::register_simulate_command(app);
  micro3d::register_evolve_command(app);
  micro3d::register_coevolve_command(app);
  micro3d::register_coevolve_measures_command(app);
  micro3d::register_evaluate_command(app);
  micro3d::register_nsga2_bench_command(app);
  micro3d::register_record_command(app);
  micro3d::register_plot_command(app);
  micro3d::register_experiment_command(app);
  micro3d::register_gallery_command(app);
  micro3d::register_replay_command(app);
  micro3d::register_sweep_command(app);
  // CLI11 would only say "a subcommand is required"; name what was typed.
  if (argc > 1 && argv[1][0] != '-' &&
      app.get_subcommands([&](CLI::App* sub) { return sub->check_name(argv[1]); }).empty()) {
    std::fprintf(stderr, "micro3d: unknown command '%s' (see --help)\n", argv[1]);
    return micro3d::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand's own exit code (already reported)
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "micro3d: %s (see --help)\n", e.what());
    return micro3d::kExitBadInput;
  } catch (const micro3d::replay::ReplayError& e) {
    std::fprintf(stderr, "micro3d: %s\n", e.what());
    return micro3d::kExitBadInput;
  } catch (const micro3d::InputError& e) {
    std::fprintf(stderr, "micro3d: %s\n", e.what());
    return micro3d::kExitBadInput;
  } catch (const micro3d::RunInterrupted& e) {
    // An experiment's run stopped at its checkpoint (Ctrl-C).
    std::fprintf(stderr, "micro3d: %s\n", e.what());
    return micro3d::kExitInterrupted;
  } catch (const micro3d::EvaluationInterrupted&) {
    // Under mpirun, a Ctrl-C while a command scored genomes outside a run
    // driver (evaluate, the experiment's statistics): nothing was written.
    std::fprintf(stderr, "micro3d: interrupted\n");
    return micro3d::kExitInterrupted;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "micro3d: error: %s\n", e.what());
    return micro3d::kExitFailure;
  }
  return micro3d::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  micro3d::cluster::Session session(argc, argv);
  if (session.worker()) return session.serve();
  return session.finish(run_command(argc, argv));
}
