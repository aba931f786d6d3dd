#include "app/experiment_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "app/paper_experiment.hpp"

namespace micro3d {

void register_experiment_command(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("experiment", "Run a whole experiment of the paper");
  cmd->require_subcommand(1);
  auto opt = std::make_shared<PaperExperimentOptions>();
  CLI::App* paper = cmd->add_subcommand(
      "paper",
      "Ten vulture runs, their unions and non-dominated sets, a zealot run against the best "
      "vulture, random chromosomes and the fronts on random scenarios; figures and report.md. "
      "Resumable: run it again to continue");
  paper->add_option("--out", opt->out, "Experiment directory")->required();
  paper->add_option("--scale", opt->scale, "quick (minutes) or full (the paper's budget)")
      ->check(CLI::IsMember({"quick", "full"}))
      ->capture_default_str();
  paper->add_option("--threads", opt->threads, "Evaluation threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  paper->add_flag("--quiet", opt->quiet, "No progress on stderr");
  add_config_dir_option(*paper, opt->config_dir);
  paper->callback([opt] { run_paper_experiment(*opt); });
}

}  // namespace micro3d
