#pragma once
// Stages 5 and 6 of docs/EXPERIMENT.md: random chromosomes on the training
// and on random scenarios, P0 and P_last on the random scenarios (R0 and
// R_last), all against the vulture runs' opponent: DIR/stats/evaluations.json,
// what `micro3d evaluate` prints for each.
#include <filesystem>

#include "experiment/paper_context.hpp"
#include "experiment/stage.hpp"
#include "report/objective_stats.hpp"

namespace micro3d {

Stage statistics_stage(const PaperContext& c, const std::filesystem::path& runs_experiment);

// How the statistics' evaluations run: progress lines on stderr, and where
// their scores are kept while they run, so that a killed stage resumes them
// (experiment/score_checkpoint.hpp; empty: not kept). The stage keeps them
// in DIR/stats and removes them once evaluations.json is written.
struct StatisticsOptions {
  bool progress = false;
  std::filesystem::path checkpoint_dir;
};

// The scale's random chromosomes (seeded by the statistics seed) against the
// experiment's opponent: on its training maps, and on the scale's random
// scenarios, counted into `work`. The stage's first half, and a
// `random-chromosomes` sweep cell.
struct RandomChromosomeStats {
  report::ObjectiveStats training, random;
};
RandomChromosomeStats random_chromosome_stats(const SimConfig& sim, const ExperimentSpec& e,
                                              const PaperSettings& settings,
                                              const PaperScale& scale, int threads, StageWork& work,
                                              const StatisticsOptions& o);

}  // namespace micro3d
