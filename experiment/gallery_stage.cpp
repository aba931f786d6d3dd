#include "experiment/gallery_stage.hpp"

#include <chrono>
#include <cstdio>

#include "base/atomic_file.hpp"
#include "experiment/gallery_reader.hpp"
#include "experiment/gallery_videos.hpp"
#include "experiment/paper_videos.hpp"
#include "experiment/video_renderer.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"
#include "report/gallery_html.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// The style micro3d-render draws with when not given --style, as the
// experiment never gives it: the page's side colours are the videos'.
std::string render_style() {
#ifdef MICRO3D_RENDER_STYLE
  return MICRO3D_RENDER_STYLE;
#else
  return "";
#endif
}

Stage page_stage(const GalleryStageOptions& o) {
  const fs::path out = o.dir / "gallery" / "index.html";
  Stage s{StageKind::kGallery, "gallery", gallery_sources(o.dir), {out}, {}};
  s.work = [o, out](StageWork&) {
    write_gallery(o.dir);
    if (o.say) o.say("gallery: " + out.string());
  };
  return s;
}

}  // namespace

// One micro3d-render video per arms-race replay, at the experiment's speed
// rule and size, and its path figure.
std::vector<Stage> gallery_clip_stages(const GalleryStageOptions& o) {
  std::vector<Stage> stages;
  const fs::path index = o.dir / "replays" / "arms-race" / "index.json";
  if (o.no_videos || !fs::exists(index)) return stages;
  fs::create_directories(o.dir / "videos" / "arms-race");
  for (const auto& r : replay::read_replay_index(index.string()).replays) {
    const std::string file = "arms-race/" + r.file;
    const fs::path replay = o.dir / "replays" / file, clip = o.dir / arms_race_clip(file);
    Stage s{StageKind::kVideo, "video " + arms_race_clip(file), {replay}, {clip}, {}};
    s.work = [o, replay, clip](StageWork& work) {
      const replay::Metadata meta = replay::ReplayReader(replay.string()).metadata();
      const auto start = std::chrono::steady_clock::now();
      run_program(render_command(o.render, {"video", {replay.string()}, clip.string()},
                                 video_speed(meta.tick_limit * meta.dt), o.video_size));
      char took[32];
      std::snprintf(
          took, sizeof took, "%.1f s",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (o.say) o.say("video " + clip.string() + ": " + took);
      ++work[Work::kClips];
    };
    stages.push_back(std::move(s));
    const fs::path figure = o.dir / arms_race_figure(file);
    Stage f{StageKind::kPathFigure, "figure " + arms_race_figure(file), {replay}, {figure}, {}};
    f.work = [o, replay, figure](StageWork& work) {
      run_program(paths_command(o.render, replay.string(), figure.string()));
      ++work[Work::kPathFigures];
      if (o.say) o.say("figure " + figure.string());
    };
    stages.push_back(std::move(f));
  }
  return stages;
}

fs::path write_gallery(const fs::path& dir) {
  GalleryOptions g;
  g.dir = dir;
  g.style = render_style();
  const std::string html = report::gallery_html(gallery_page(g));
  fs::create_directories(dir / "gallery");
  const fs::path out = dir / "gallery" / "index.html";
  write_file_atomically(out.string(), html);
  return out;
}

std::vector<Stage> gallery_stages(const GalleryStageOptions& o) {
  // The page's inputs are the files present now: a clip rendered by this
  // invocation is not among them, but the page is then new anyway.
  std::vector<Stage> stages = gallery_clip_stages(o);
  stages.push_back(page_stage(o));
  return stages;
}

}  // namespace micro3d
