#pragma once
// `micro3d experiment paper`: the paper's experiments end to end, as a
// sequence of stages (experiment/stage.hpp), resumable by running it again.
// The scales and the opponent chain are configuration
// (configs/experiments/paper.yaml). docs/EXPERIMENT.md.
#include <string>

#include "experiment/stage_log.hpp"

namespace micro3d {

struct PaperExperimentOptions {
  std::string out;
  std::string scale = "quick";  // a scale of configs/experiments/paper.yaml
  std::string chain;            // baseline or paper; empty: the scale's
  std::string config_dir;
  int threads = 0;
  bool quiet = false;
  // A directory whose configuration changed since it was made: refused, or
  // with this, the stages that read the changed files are redone.
  bool redo_changed = false;
  // The videos (experiment/paper_videos.hpp): the micro3d-render to run
  // (resolved with find_renderer before any stage starts), no rendering at
  // all, and the frame size (empty: the render style's).
  std::string render;
  bool no_videos = false;
  std::string video_size;
  // Told of each stage as it ends or is found done (quiet or not).
  StageLog::Observer on_stage;
};

void run_paper_experiment(const PaperExperimentOptions& options);

}  // namespace micro3d
