#include "app/sweep_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "experiment/sweep_run.hpp"

namespace micro3d {
namespace {

// "3", "1,4,7", "2-5,9": 1-based cell numbers, as 0-based indices.
std::vector<int> parse_cells(const std::string& text) {
  std::vector<int> cells;
  std::size_t at = 0;
  auto bad = [&] {
    return InputError("--cells '" + text + "': expected numbers and ranges, e.g. 1,4-7");
  };
  while (at < text.size()) {
    std::size_t end = text.find(',', at);
    if (end == std::string::npos) end = text.size();
    const std::string part = text.substr(at, end - at);
    const std::size_t dash = part.find('-');
    try {
      std::size_t used = 0;
      const int lo = std::stoi(part.substr(0, dash), &used);
      if (used != (dash == std::string::npos ? part.size() : dash)) throw bad();
      int hi = lo;
      if (dash != std::string::npos) {
        hi = std::stoi(part.substr(dash + 1), &used);
        if (used != part.size() - dash - 1) throw bad();
      }
      if (lo < 1 || hi < lo) throw bad();
      for (int c = lo; c <= hi; ++c) cells.push_back(c - 1);
    } catch (const std::logic_error&) {
      throw bad();
    }
    at = end + 1;
  }
  if (cells.empty()) throw bad();
  return cells;
}

}  // namespace

void register_sweep_command(CLI::App& parent) {
  auto o = std::make_shared<SweepOptions>();
  auto cells = std::make_shared<std::string>();
  CLI::App* cmd = parent.add_subcommand(
      "sweep",
      "Run every cell of a factorial design over the model's readings (configs/sweeps/) as a "
      "resumable experiment, score each on the paper's eight claims, and write sweep.csv, "
      "effects.csv and effects.png. Resumable: run it again to continue (docs/SWEEP.md)");
  cmd->add_option("--design", o->design, "The design file (e.g. configs/sweeps/fidelity.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Sweep directory")->required();
  cmd->add_option("--cells", *cells,
                  "Run only these cells (1-based: 3, 1,4-7), e.g. one per Slurm array task; "
                  "the others are left as they are");
  cmd->add_flag("--summarise", o->summarise_only,
                "Run no cell; rewrite sweep.csv, effects.csv and the figure from the finished "
                "cells (after a job array)");
  cmd->add_option("--threads", o->threads, "Evaluation threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_flag("--verbose", o->verbose,
                "Also the progress of each cell's experiment (its runs' generations)");
  auto pipeline = std::make_shared<std::string>();
  cmd->add_option("--experiment", *pipeline,
                  "What each cell runs, instead of the design's own: paper (the whole "
                  "experiment, eight claims) or random-chromosomes (the scale's random "
                  "chromosomes alone, claims C4 and C5, seconds a cell)")
      ->check(CLI::IsMember(names_of(kSweepPipelineNames)));
  cmd->add_option("--scale", o->scale,
                  "The cells' scale (of their experiments/paper.yaml) instead of the design's");
  auto plan = std::make_shared<std::string>();
  cmd->add_option("--plan", *plan,
                  "The cells of another plan over the design's factors than its own: "
                  "one-at-a-time (the base configuration, then each other level alone) or full")
      ->check(CLI::IsMember({"one-at-a-time", "full"}));
  cmd->add_option("--levels", o->levels,
                  "Run these cells instead of the design's: each 'factor=level,factor=level' "
                  "(unnamed factors at their first level) or 'base'; repeat for more cells. "
                  "sweep.md of a finished screen gives the combination its main effects "
                  "predict best in this form");
  add_config_dir_option(*cmd, o->config_dir);
  cmd->callback([o, cells, pipeline, plan] {
    if (!cells->empty()) o->cells = parse_cells(*cells);
    if (!pipeline->empty()) o->pipeline = value_named(kSweepPipelineNames, *pipeline);
    if (!plan->empty()) o->plan = value_named(kDesignKindNames, *plan);
    run_sweep(*o);
  });
}

}  // namespace micro3d
