// micro3d-render: replays into videos, comparisons and reels, off-screen.
// Reads replays (and the index micro3d record writes) and nothing else.
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/enum_names.hpp"
#include "base/text_formats.hpp"
#include "render/heap_tuning.hpp"
#include "render/jobs.hpp"
#include "render/paths.hpp"
#include "render/render_error.hpp"
#include "render/style.hpp"
#include "render/video_format.hpp"

namespace {

using namespace micro3d::render;

struct Common {
  std::string style_file = MICRO3D_RENDER_STYLE;
  std::string size, camera, preset, inset;
  int fps = 0, crf = -1, follow = -1;
  double speed = 0, slowmo = 0;
  bool im_targets = false, no_hud = false, rings = false;
  OutputOptions out;
};

void add_common(CLI::App& cmd, Common& c, bool still) {
  cmd.add_option("-o,--out", c.out.out,
                 std::string("Output video: .mp4 (H.264), .webm (VP9), .gif or .webp (animated; ") +
                     "480 px wide at 15 fps unless --size, --fps)" +
                     (still ? "; or the PNG of --frame" : ""));
  if (still)
    cmd.add_option("--frame", c.out.frame_time, "Write one still PNG at this game time (seconds)")
        ->check(CLI::NonNegativeNumber);
  cmd.add_option("--png-frames", c.out.png_frames, "Write every frame as DIR/frame-NNNNN.png");
  cmd.add_option("--raw", c.out.raw, "Write raw RGBA frames to standard output ('-')");
  cmd.add_option("--style", c.style_file, "Style file")->capture_default_str();
  cmd.add_option("--size", c.size, "Frame size WxH (default 1280x720; even numbers)");
  cmd.add_option("--fps", c.fps, "Video frames per second (default 30)")->check(CLI::Range(1, 240));
  cmd.add_option("--speed", c.speed, "Game seconds per video second (default 4)")
      ->check(CLI::Range(0.01, 1000.0));
  cmd.add_option("--crf", c.crf, "libx264 quality, 0..51 (default 20; .mp4 only)")
      ->check(CLI::Range(0, 51));
  cmd.add_option("--preset", c.preset, "libx264 preset (default veryfast; .mp4 only)")
      ->check(CLI::IsMember(x264_presets()));
  cmd.add_option("--camera", c.camera, "Camera: " + micro3d::name_list(kCameraModeNames))
      ->check(CLI::IsMember(micro3d::names_of(kCameraModeNames)));
  cmd.add_option("--follow", c.follow, "Unit to follow (with --camera follow)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--inset", c.inset,
                 "Overview inset: " + micro3d::name_list(kInsetModeNames) +
                     " (default top with the director camera, none with the others)")
      ->check(CLI::IsMember(micro3d::names_of(kInsetModeNames)));
  cmd.add_option("--slowmo", c.slowmo,
                 "Slow motion round deaths and first contact: game time this many times slower "
                 "(default 1: none)")
      ->check(CLI::Range(1.0, 100.0));
  cmd.add_flag("--rings", c.rings, "Each player unit's weapon reach and cooldown");
  cmd.add_option("--camera-log", c.out.camera_log,
                 "Write what every frame shows of each living unit as CSV (docs/RENDER.md); "
                 "with no other output, the log alone, nothing rendered");
  cmd.add_flag("--im-targets", c.im_targets, "Mark each side's influence-map target");
  cmd.add_flag("--no-hud", c.no_hud, "No HUD");
  cmd.add_option("--gl", c.out.gl,
                 "OpenGL back-end: osmesa, egl, or auto (OSMesa, else EGL surfaceless)")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}))
      ->capture_default_str();
  cmd.add_flag("--verbose", c.out.verbose, "Print the OpenGL renderer");
  cmd.add_flag("--quiet", c.out.quiet, "No progress bar");
}

RenderStyle resolve(const Common& c) {
  RenderStyle s = load_style(c.style_file);
  if (!c.size.empty()) {
    const std::optional<micro3d::FrameSize> size = micro3d::parse_frame_size(c.size);
    if (!size) throw BadInput("--size '" + c.size + "': expected WIDTHxHEIGHT, e.g. 1920x1080");
    const int w = size->width, h = size->height;
    if (w < 16 || h < 16 || w > 7680 || h > 4320)
      throw BadInput("--size '" + c.size + "': from 16x16 to 7680x4320");
    if (w % 2 || h % 2) throw BadInput("--size '" + c.size + "': width and height must be even");
    s.width = w, s.height = h;
  }
  if (c.fps > 0) s.fps = c.fps;
  if (c.speed > 0) s.speed = c.speed;
  if (c.slowmo > 0) s.slowmo = c.slowmo;
  if (c.crf >= 0) s.crf = c.crf;
  if (!c.preset.empty()) s.preset = c.preset;
  // --camera was checked against the names already.
  if (!c.camera.empty()) s.camera.mode = *micro3d::value_named(kCameraModeNames, c.camera);
  if (c.follow >= 0) {
    s.camera.follow_unit = c.follow;
    if (c.camera.empty()) s.camera.mode = CameraMode::kFollow;
  }
  if (!c.inset.empty()) {
    s.inset = *micro3d::value_named(kInsetModeNames, c.inset);
    s.inset_forced = true;
  }
  if (c.rings) s.rings = true;
  if (c.im_targets) s.show_im_targets = true;
  if (c.no_hud) s.show_hud = false;
  // A video's format is its extension's, checked before anything is read.
  if (!c.out.out.empty() && c.out.frame_time < 0) {
    const VideoFormat format = video_format_of(c.out.out);
    if (format != VideoFormat::kMp4 && (c.crf >= 0 || !c.preset.empty()))
      throw BadInput(c.out.out + ": --crf and --preset set libx264, which only .mp4 uses");
    if (is_animation_format(format)) {
      if (c.size.empty()) {
        s.height = height_for_width(kAnimationDefaultWidth, s.width, s.height);
        s.width = kAnimationDefaultWidth;
      }
      if (c.fps <= 0) s.fps = kAnimationDefaultFps;
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  tune_heap_for_frames();
  CLI::App app{
      "micro3d-render: skirmish replays (.m3r) into videos (MP4, WebM, GIF, WebP), off-screen"};
  app.set_version_flag("--version", "micro3d-render " MICRO3D_VERSION);
  app.require_subcommand(1);

  Common video_opt, compare_opt, reel_opt;
  std::string replay, index;
  std::vector<std::string> replays;
  CLI::App* video = app.add_subcommand("video", "One replay as a video (or a still, or frames)");
  video->add_option("REPLAY", replay, "Replay file (.m3r)")->required();
  add_common(*video, video_opt, true);
  CLI::App* compare =
      app.add_subcommand("compare",
                         "2 to 9 replays side by side, synchronised in game time; or, with "
                         "--overlay, two in one scene");
  compare->add_option("REPLAYS", replays, "Replay files")->required()->expected(2, 9);
  bool overlay = false;
  compare->add_flag("--overlay", overlay,
                    "Two replays of one scenario and seed in one scene: the second's member side "
                    "translucent over the first (its opponents and shots are the first's)");
  add_common(*compare, compare_opt, true);
  CLI::App* reel =
      app.add_subcommand("reel", "A title card, each replay with a caption card, a closing card");
  reel->add_option("INDEX", index, "index.json of micro3d record, or its folder")->required();
  add_common(*reel, reel_opt, false);
  std::vector<std::string> reel_clips;
  reel->add_option("--clips", reel_clips,
                   "Each replay's video, already rendered with the same style and format (.mp4 "
                   "or .webm), in the index's order: only the cards are drawn, and the reel is "
                   "joined from their packets and the clips' (nothing encoded twice)")
      ->expected(1, -1);

  std::string paths_replay, paths_out, paths_style = MICRO3D_RENDER_STYLE;
  CLI::App* paths = app.add_subcommand(
      "paths", "Every unit's trajectory as a figure: top and side views, time as colour, deaths");
  paths->add_option("REPLAY", paths_replay, "Replay file (.m3r)")->required();
  paths->add_option("-o,--out", paths_out, "Output figure: .svg or .png")->required();
  paths->add_option("--style", paths_style, "Style file")->capture_default_str();

  if (argc > 1 && argv[1][0] != '-' &&
      app.get_subcommands([&](CLI::App* sub) { return sub->check_name(argv[1]); }).empty()) {
    std::fprintf(stderr, "micro3d-render: unknown command '%s' (see --help)\n", argv[1]);
    return 2;
  }
  try {
    app.parse(argc, argv);
    if (video->parsed()) run_video(replay, resolve(video_opt), video_opt.out);
    if (compare->parsed() && overlay) {
      if (replays.size() != 2)
        throw BadInput("compare --overlay takes two replays, the solid one first");
      run_overlay(replays[0], replays[1], resolve(compare_opt), compare_opt.out);
    } else if (compare->parsed()) {
      run_compare(replays, resolve(compare_opt), compare_opt.out);
    }
    if (reel->parsed()) run_reel(index, resolve(reel_opt), reel_opt.out, reel_clips);
    if (paths->parsed()) run_paths(paths_replay, load_style(paths_style), paths_out);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "micro3d-render: %s (see --help)\n", e.what());
    return 2;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "micro3d-render: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "micro3d-render: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
