#pragma once
// DIR/report.md of `micro3d experiment paper`: what ran, the figures, the
// videos, and this run's numbers beside the paper's.
#include <string>
#include <vector>

#include "report/objective_stats.hpp"

namespace micro3d {

struct PaperReport {
  std::string scale, config_dir, experiment_file;
  int seeds = 0, generations = 0, population = 0;
  double seconds = 0;               // this invocation
  double total_seconds = 0;         // every finished invocation, this one included
  double top[2] = {0, 0};           // P_last's member with the most survival
  double bottom_right[2] = {0, 0};  // and with the most damage done
  report::ObjectiveStats random_training, random_random, r0, rlast;
  int random_scenario_zealots = 0, random_scenario_vultures = 0;  // units per side
  std::vector<std::string> videos;                                // file names in DIR/videos
};

std::string paper_report_markdown(const PaperReport& r);

}  // namespace micro3d
