#pragma once
// The opponent chain (configs/experiments/paper.yaml, --chain) as stages:
// which runs play whom, and the experiment files it generates. Everything
// after these stages (statistics, figures, replays, report) is the same for
// both chains, reading the files they leave.
//   baseline: the vulture runs against the baseline zealots, the fronts,
//             then the zealot run against P_last's member with the most
//             damage done.
//   paper:    one vulture run against the baseline zealots, the zealot run
//             against its front's member with the most damage done, the
//             vulture runs against the zealot run's, then the fronts.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/paper_context.hpp"
#include "experiment/paper_report.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

struct ChainPlan {
  std::vector<Stage> stages;                // in order: runs, experiment files, fronts
  std::vector<std::filesystem::path> runs;  // the vulture runs of P0 and P_last
  std::filesystem::path runs_experiment;    // their experiment file
  std::filesystem::path first;              // the run of the vultures' front-evolution figure
  std::filesystem::path zealots;            // the zealot run
};

ChainPlan plan_chain(const PaperContext& c);

// What the report says of the chain: each stage's runs, experiment and
// opponent, and the vulture runs' opponent; read from the stages' files.
struct ChainDescription {
  std::vector<PaperStage> stages;
  std::string statistics_opponent;
};
ChainDescription describe_chain(const PaperContext& c, const ChainPlan& plan);

}  // namespace micro3d
