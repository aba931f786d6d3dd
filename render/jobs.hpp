#pragma once
// The three jobs of micro3d-render: a video of one replay, a comparison grid
// of 2 to 9, and a reel of a recorded run (title, captions, closing card).
#include <string>
#include <vector>

#include "render/style.hpp"

namespace micro3d::render {

struct OutputOptions {
  std::string out;         // -o: MP4, or the PNG of --frame
  double frame_time = -1;  // --frame T: a still at game time T
  std::string png_frames;  // --png-frames DIR
  std::string raw;         // --raw -
  std::string gl = "auto";
  bool verbose = false;
  bool quiet = false;
};

void run_video(const std::string& replay, const RenderStyle& style, const OutputOptions& out);
void run_compare(const std::vector<std::string>& replays, const RenderStyle& style,
                 const OutputOptions& out);
// `index`: an index.json (replays/replay_index.hpp) as `micro3d record` and
// `micro3d experiment paper` write it, or the folder holding it; each
// caption from the replay itself.
void run_reel(const std::string& index, const RenderStyle& style, const OutputOptions& out);

}  // namespace micro3d::render
