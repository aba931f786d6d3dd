#pragma once
// Stage 1 of `micro3d experiment coevolution`: the runs. The co-evolution
// runs (seeds 1..seeds, runs/coevolution-seed-NN), the mixed-sides
// co-evolution (runs/mixed-seed-01), and the one-sided references as the
// paper's chain makes them: FVultures against the baseline
// (runs/vultures-seed-01), FZealots against that run's front member with the
// most damage done (experiments/zealots.yaml, runs/zealots-seed-01), the
// mixed player against the baseline mix (runs/mixed-reference-seed-01).
// Each run is a stage done when its last generation's files are written;
// otherwise started, or continued from its checkpoint.
#include <vector>

#include "experiment/coevolution_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

std::vector<Stage> coevolution_run_stages(const CoevolutionContext& c);

}  // namespace micro3d
