#pragma once
// configs/experiments/coevolution-experiment.yaml: the scales of `micro3d
// experiment coevolution` (docs/COEVOLUTION.md, "experiment coevolution"),
// each naming its experiment files and sizes. Read strictly (base's
// MapReader): an unknown or missing key is one line naming file, line and key.
#include <cstdint>
#include <string>
#include <vector>

namespace micro3d {

struct CoevolutionScale {
  std::string name;
  std::string coevolution;      // co-evolution file of the vultures-against-zealots runs
  int seeds = 0;                // those runs: seeds 1..seeds
  std::string mixed;            // co-evolution file of the mixed-sides run (seed 1)
  std::string vultures;         // one-sided: FVultures against the baseline
  std::string mixed_reference;  // one-sided: the mixed player against the baseline mix
  int random_scenarios = 0;     // robustness on random placements
  int measures_every = 1;       // ciao.csv: every N-th generation's champions (and the last)
  int reel_every = 1;           // the arms-race reel: generations 0, N, 2N, ..., and the last
  std::string reel_scenario;    // the reel's and the comparison's training scenario
};

struct CoevolutionExperimentSettings {
  std::string file;
  std::uint64_t statistics_seed = 0;
  std::vector<CoevolutionScale> scales;  // in file order
};

// Files resolved against `path`. Throws InputError.
CoevolutionExperimentSettings load_coevolution_experiment_settings(const std::string& path);
// The scale called `name`; InputError "--scale 'NAME': FILE has a, b" otherwise.
const CoevolutionScale& find_coevolution_scale(const CoevolutionExperimentSettings& settings,
                                               const std::string& name);

}  // namespace micro3d
