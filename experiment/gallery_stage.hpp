#pragma once
// The gallery as the last stages of `micro3d experiment paper` and
// `experiment coevolution`, and as `micro3d gallery`: DIR/gallery/
// index.html (experiment/gallery_reader.hpp, report/gallery_html.hpp),
// written atomically. Before it, for the co-evolution experiment, one
// micro3d-render clip per arms-race replay (videos/arms-race/), so that
// each champion has a video of its own.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "experiment/stage.hpp"

namespace micro3d {

// DIR/gallery/index.html; returns its path.
std::filesystem::path write_gallery(const std::filesystem::path& dir);

struct GalleryStageOptions {
  std::filesystem::path dir;
  std::string render;      // the micro3d-render to run (find_renderer)
  std::string video_size;  // "" or WxH, as the experiment's other videos
  bool no_videos = false;
  std::function<void(const std::string&)> say;
};

// The clips' stages (none without videos or arms-race replays), then the
// page's. Build them after the replays' stages have run: they read the
// replay indexes.
std::vector<Stage> gallery_stages(const GalleryStageOptions& options);

// The clips' stages alone: the co-evolution experiment runs them before its
// arms-race reel, which is joined from these clips (gallery_stages then
// finds them done).
std::vector<Stage> gallery_clip_stages(const GalleryStageOptions& options);

}  // namespace micro3d
