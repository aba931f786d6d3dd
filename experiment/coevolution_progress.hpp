#pragma once
// Stage 2 of `micro3d experiment coevolution`: each co-evolution run's
// progress measures, as `micro3d coevolve-measures --run RUN --every N`
// writes them: RUN/ciao.csv and RUN/master_tournament.csv (the scale's
// measures_every), and their figures as `micro3d plot --kind ciao` and
// `--kind master-tournament` draw them: DIR/figures/ciao-RUN.svg/.png and
// master-RUN.svg/.png.
#include <filesystem>
#include <vector>

#include "experiment/coevolution_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// The runs whose measures the experiment computes: the co-evolution runs,
// then the mixed run.
std::vector<std::filesystem::path> measured_runs(const CoevolutionContext& c);

std::vector<Stage> progress_stages(const CoevolutionContext& c);

}  // namespace micro3d
