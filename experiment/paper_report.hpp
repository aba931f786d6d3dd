#pragma once
// DIR/report.md of `micro3d experiment paper`: what ran (the opponent chain,
// each stage and its opponent), the figures, the videos, this run's numbers
// beside the paper's, and the `micro3d evaluate` commands that recompute them.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "replays/behaviour_summary.hpp"
#include "report/objective_stats.hpp"
#include "report/paper_claims.hpp"

namespace micro3d {

// One stage of the opponent chain: its runs and what they played against.
struct PaperStage {
  std::string what;        // "FZealots, seed 1"
  std::string runs;        // "runs/zealots-seed-01"
  std::string experiment;  // its experiment file
  std::string opponent;    // "the baseline FZealots", "member 57 of runs/... (...)"
};

// One folder of the experiment's replays, summarised side by side.
struct PaperBehaviour {
  std::string folder;  // "replays/vultures"
  std::array<replay::SideSummary, replay::kSides> sides;
};

struct PaperReport {
  std::string scale, chain, out, config_dir;
  std::string experiment_file;  // the vulture runs' of P0 and P_last
  std::vector<PaperStage> stages;
  std::string statistics_opponent;  // of those runs, which the statistics play too
  int plot_every = 5;               // generations between the fronts of the evolution figures
  int seeds = 0, generations = 0, population = 0;
  std::uint64_t statistics_seed = 0;  // of the random chromosomes and scenarios
  int random_scenarios = 0;
  double seconds = 0;               // this invocation
  double total_seconds = 0;         // every finished invocation, this one included
  double top[2] = {0, 0};           // P_last's member with the most survival
  double bottom_right[2] = {0, 0};  // and with the most damage done
  report::ObjectiveStats random_training, random_random, r0, rlast;
  int random_scenario_zealots = 0, random_scenario_vultures = 0;  // units per side
  std::vector<std::string> videos;                                // file names in DIR/videos
  report::PaperClaims claims;             // the paper's eight claims (report/paper_claims.hpp)
  std::vector<PaperBehaviour> behaviour;  // the replay folders that hold replays
};

std::string paper_report_markdown(const PaperReport& r);

}  // namespace micro3d
