#pragma once
// Stage 5 of `micro3d experiment coevolution`: DIR/report.md, from the files
// the other stages wrote: what ran (scale, seeds, settings, times), the
// final champions, the robustness table with a summary per controller and
// what it says, the figures and videos.
#include <chrono>

#include "experiment/coevolution_context.hpp"
#include "experiment/coevolution_robustness.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// A controller's robustness: its scores (damage done + survival) / 2 against
// the opponents of the table it did not evolve against (or with), by
// scenario set.
struct RobustnessSummary {
  std::string group;
  ControllerOrigin evaluated_kind = ControllerOrigin::kCoevolved;
  std::string side_name, scenarios;
  int controllers = 0;  // evaluated controllers of that kind (seeds)
  int opponents = 0;    // rows
  double mean = 0;      // mean over the rows
  double worst = 0;     // the least of the rows
};
std::vector<RobustnessSummary> summarise_robustness(const std::vector<RobustnessRow>& rows);

Stage coevolution_report_stage(const CoevolutionContext& c,
                               std::chrono::steady_clock::time_point start);

}  // namespace micro3d
