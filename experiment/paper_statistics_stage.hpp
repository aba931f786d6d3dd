#pragma once
// Stages 5 and 6 of docs/EXPERIMENT.md: random chromosomes on the training
// and on random scenarios, P0 and P_last on the random scenarios (R0 and
// R_last), all against the vulture runs' opponent: DIR/stats/evaluations.json,
// what `micro3d evaluate` prints for each.
#include <filesystem>

#include "experiment/paper_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

Stage statistics_stage(const PaperContext& c, const std::filesystem::path& runs_experiment);

}  // namespace micro3d
