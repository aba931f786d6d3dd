#pragma once
// Stage 7 of `micro3d experiment paper`: replays of P_last's extremes and
// knee and of the zealot run's extremes, and their videos, rendered by the
// separate program micro3d-render (spawned, never linked). Resumable: a
// replay or video already present is kept. docs/EXPERIMENT.md.
#include <string>

#include "app/paper_experiment.hpp"
#include "loaders/sim_config.hpp"

namespace micro3d {

// The micro3d-render to run: `given` (a path, or a name looked up in PATH),
// else micro3d-render next to this program, else ../render/micro3d-render
// from it (the build tree). Throws InputError (one line: how to pass
// --render or --no-videos) when there is none.
std::string find_renderer(const std::string& given);

// Throws InputError unless `size` is empty or WIDTHxHEIGHT with even
// numbers from 16x16 to 7680x4320.
void check_video_size(const std::string& size);

// Records into OUT/replays/ and, unless o.no_videos, renders with o.render
// into OUT/videos/; the runs and fronts of stages 1 to 4 must exist.
void record_paper_videos(const PaperExperimentOptions& o, const SimConfig& sim);

}  // namespace micro3d
