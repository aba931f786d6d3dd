#pragma once
// `micro3d experiment coevolution`: the co-evolution experiment of issue 13
// end to end, as stages (experiment/stage.hpp), resumable by running it
// again (docs/COEVOLUTION.md, "experiment coevolution"): co-evolution runs
// and one-sided reference runs, the progress measures, the robustness
// table, the arms-race reel and the comparison of the final champions, and
// report.md. The scales are configuration
// (configs/experiments/coevolution-experiment.yaml).
#include <string>

namespace micro3d {

struct CoevolutionExperimentOptions {
  std::string out;
  std::string scale = "quick";  // a scale of coevolution-experiment.yaml
  std::string config_dir;
  int threads = 0;
  bool quiet = false;
  bool redo_changed = false;  // as PaperExperimentOptions::redo_changed
  std::string render;         // micro3d-render, resolved with find_renderer before any stage
  bool no_videos = false;
  std::string video_size;  // empty: the render style's
};

void run_coevolution_experiment(const CoevolutionExperimentOptions& options);

}  // namespace micro3d
