#pragma once
// The videos of the front members' replays, rendered by micro3d-render into
// DIR/videos/: one per member (experiment/video_choice.hpp) with its path
// figure beside it (micro3d-render paths, an SVG the gallery shows next to
// the video), P_last's members side by side (compare-plast.mp4), and a reel
// of the member videos' replays (reel.mp4, of DIR/replays/reel.json). Each
// video and each figure is a stage.
#include <vector>

#include "experiment/paper_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// Every game second plays in at most this much video time (the render
// style's default speed, 4x), and longer skirmishes faster, so that one
// lasts at most kMaxClipSeconds of video: a full-scale 300-s skirmish plays
// at 10x in 30 s.
constexpr double kMinSpeed = 4;
constexpr double kMaxClipSeconds = 30;
double video_speed(double skirmish_seconds);

// The stages, from the replays' own facts (the replays stage must have run).
std::vector<Stage> video_stages(const PaperContext& c);

}  // namespace micro3d
