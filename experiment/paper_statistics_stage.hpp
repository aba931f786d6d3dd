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

// The scale's random chromosomes (seeded by the statistics seed) against the
// experiment's opponent: on its training maps, and on the scale's random
// scenarios, counted into `work`, with progress on stderr if `show_progress`.
// The stage's first half, and a `random-chromosomes` sweep cell.
struct RandomChromosomeStats {
  report::ObjectiveStats training, random;
};
RandomChromosomeStats random_chromosome_stats(const SimConfig& sim, const ExperimentSpec& e,
                                              const PaperSettings& settings,
                                              const PaperScale& scale, int threads, StageWork& work,
                                              bool show_progress);

}  // namespace micro3d
