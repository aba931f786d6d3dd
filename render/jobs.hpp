#pragma once
// The three jobs of micro3d-render: a video of one replay, a comparison grid
// of 2 to 9, and a reel of a recorded run (title, captions, closing card).
#include <string>
#include <vector>

#include "render/style.hpp"
#include "replays/replay.hpp"
#include "replays/replay_index.hpp"

namespace micro3d::render {

struct OutputOptions {
  std::string out;         // -o: MP4, or the PNG of --frame
  double frame_time = -1;  // --frame T: a still at game time T
  std::string png_frames;  // --png-frames DIR
  std::string raw;         // --raw -
  std::string camera_log;  // --camera-log FILE.csv (render/camera_log.hpp)
  std::string gl = "auto";
  bool verbose = false;
  bool quiet = false;
};

void run_video(const std::string& replay, const RenderStyle& style, const OutputOptions& out);
void run_compare(const std::vector<std::string>& replays, const RenderStyle& style,
                 const OutputOptions& out);
// A ghost comparison (render/ghost_overlay.hpp): `second`'s member side
// translucent over `first`, one scene, full frame.
void run_overlay(const std::string& first, const std::string& second, const RenderStyle& style,
                 const OutputOptions& o);
// `index`: an index.json (replays/replay_index.hpp) as `micro3d record` and
// `micro3d experiment paper` write it, or the folder holding it; each
// caption from the replay itself. With `clips` (each replay's video, in the
// index's order, rendered with the same style and format), only the cards
// are drawn and the reel is joined from them and the clips' packets; its
// clips are then exactly those files.
void run_reel(const std::string& index, const RenderStyle& style, const OutputOptions& out,
              const std::vector<std::string>& clips = {});

// The reel's title card lines, from its replays (metas[k] of index entry
// k): front members or plain skirmishes, how many, and whom the members
// played (each distinct opponent: its side, units and controller).
std::vector<std::string> reel_title_lines(const replay::ReplayIndex& index,
                                          const std::vector<const replay::Metadata*>& metas);

}  // namespace micro3d::render
