// micro3d-render end to end: the picture puts units where the camera says,
// videos decode with the promised codec, size, frame count and duration, a
// still matches the video frame at its time, comparisons and reels have the
// expected layout and length, and bad input is refused with nothing written.
#include <gtest/gtest.h>

#include <cairo.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/compositor.hpp"
#include "render/gl_context.hpp"
#include "render/jobs.hpp"
#include "render/playback.hpp"
#include "render/render_error.hpp"
#include "render/style.hpp"
#include "render/video_format.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"
#include "tests/render/two_unit_replay.hpp"
#include "tests/render/video_probe.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::temp_path;

const std::string kStyle = MICRO3D_TEST_CONFIG_DIR "/render.yaml";

// Under `scripts/test --sanitize` the renderers run with LeakSanitizer's
// use_tls=0. Its scan of thread-local storage crashes in the short webm clips
// below ("Tracer caught signal 11", then "LeakSanitizer has encountered a
// fatal error", and no check at all). The crash depends on the output path's
// length, so it comes from the layout of glibc's dynamic TLS; it is an LSan
// fault (google/sanitizers#1353), not ours. Without the TLS scan, memory
// reachable only from thread-local storage counts as leaked, which makes the
// check stricter. Two system libraries keep such memory, glib and libsrt (by
// way of libavformat), and tests/lsan.supp names them.
test::CommandResult render(const std::string& args) {
  const char* lsan = std::getenv("LSAN_OPTIONS");
  const std::string binary =
      lsan ? "env 'LSAN_OPTIONS=" + std::string(lsan) + ":use_tls=0' " MICRO3D_RENDER_BINARY
           : std::string(MICRO3D_RENDER_BINARY);
  return test::run_program(binary, args);
}

// A command that exited 0; otherwise its exit code and stderr, so that a
// failure says why (a sanitizer's report, say).
::testing::AssertionResult succeeded(const test::CommandResult& r) {
  if (r.code == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "exit code " << r.code << ", stderr:\n" << r.err;
}

// A vulture (side 0) circling at the centre of the world and a zealot (side 1)
// standing off to the east; `seconds` of game time at 10 Hz.
replay::Replay tiny_replay(double seconds, double radius = 150) {
  return test::two_unit_replay("tiny", seconds, {2000, 2000, 500}, [&](int t, replay::Frame& f) {
    const double a = 0.05 * t;
    f.px[0] = 1000 + radius * std::cos(a), f.py[0] = 1000 + radius * std::sin(a), f.pz[0] = 200;
    f.hx[0] = -std::sin(a), f.hy[0] = std::cos(a), f.hz[0] = 0;
    f.vx[0] = 30 * f.hx[0], f.vy[0] = 30 * f.hy[0];
    f.px[1] = 1400, f.py[1] = 1000, f.pz[1] = 200;
    f.hx[1] = -1, f.hy[1] = 0, f.hz[1] = 0;
  });
}

std::string write_tiny(const std::string& name, double seconds) {
  const std::string path = temp_path(name);
  replay::save_replay(path, tiny_replay(seconds));
  return path;
}

// The auto camera keeps a fast chase in the picture: at 10x, a vulture
// fleeing at 64 units/s with a zealot behind it crosses 640 units per video
// second, more than the smoothed framing would follow on its own.
TEST(Render, AutoCameraKeepsAChaseInFrame) {
  replay::Replay r = tiny_replay(120);
  for (auto& f : r.frames) {
    const double t = f.tick * 0.1;
    f.px[0] = 100 + 64 * t, f.py[0] = 1000, f.pz[0] = 300;
    f.px[1] = 100 + 64 * t - 120 - 20 * std::sin(t), f.py[1] = 1000, f.pz[1] = 250;
    f.hx[0] = f.hx[1] = 1, f.hy[0] = f.hy[1] = 0;
  }
  r.meta.world_max = {10000, 2000, 500};
  const std::string path = temp_path("chase.m3r");
  replay::save_replay(path, r);
  RenderStyle style = load_style(kStyle);
  style.camera.mode = CameraMode::kAuto;
  style.speed = 10;
  const auto clip = load_clip(path, style);
  int frames = 0;
  for (int frame = 0; frame * style.speed / style.fps <= 119; frame += 5, ++frames) {
    const Camera& camera = clip->camera->at(frame);
    const Eigen::Matrix4d vp = view_projection(camera, double(style.width) / style.height);
    SceneFrame scene;
    clip->playback->scene_at(frame * style.speed / style.fps, scene);
    for (int unit = 0; unit < 2; ++unit) {
      const Projected p = project(vp, style.width, style.height, scene.units[unit].position);
      ASSERT_GT(p.depth, 0);
      EXPECT_TRUE(p.x >= 0 && p.x < style.width && p.y >= 0 && p.y < style.height)
          << "frame " << frame << ", unit " << unit << " at " << p.x << "," << p.y;
    }
  }
  EXPECT_GT(frames, 50);
  fs::remove(path);
}

TEST(Render, AUnitAppearsInItsSideColourWhereTheCameraProjectsIt) {
  const std::string path = write_tiny("projection.m3r", 4);
  RenderStyle style = load_style(kStyle);
  style.show_hud = false;
  style.trail_seconds = 0;
  style.camera.mode = CameraMode::kTop;
  const auto clip = load_clip(path, style);
  auto gl = create_gl_context("osmesa");
  Compositor compositor(*gl, style, *clip);
  Image image;
  const int frame = 10;
  compositor.render({{clip.get(), frame, {0, 0, style.width, style.height}, Label::kNone}}, image);
  const Camera& camera = clip->camera->at(frame);
  const Eigen::Matrix4d vp = view_projection(camera, double(style.width) / style.height);
  SceneFrame scene;
  clip->playback->scene_at(frame * style.speed / style.fps, scene);
  for (int unit = 0; unit < 2; ++unit) {
    const Projected p = project(vp, style.width, style.height, scene.units[unit].position);
    ASSERT_GT(p.depth, 0);
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    ASSERT_TRUE(x >= 0 && x < style.width && y >= 0 && y < style.height) << x << "," << y;
    const std::uint8_t* px = image.row(y) + 4 * x;  // B, G, R, A
    const int b = px[0], r = px[2];
    if (unit == 0)
      EXPECT_GT(b, r + 60) << "the vulture (player, blue) at " << x << "," << y;
    else
      EXPECT_GT(r, b + 60) << "the zealot (opponent, orange) at " << x << "," << y;
    // A few pixels to the side is the ground, not the unit.
    const std::uint8_t* off = image.row(y) + 4 * std::min(style.width - 1, x + 40);
    EXPECT_LT(std::abs(off[0] - off[2]), 60);
  }
  fs::remove(path);
}

TEST(Render, VideoHasTheCodecSizeFramesAndDurationPromised) {
  const std::string path = write_tiny("video.m3r", 6);
  const std::string out = temp_path("video.mp4");
  const CommandResult r = render("video " + path + " -o " + out +
                                 " --size 320x240 --fps 24 --speed 2 --preset ultrafast --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const VideoInfo v = probe_video(out);
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pix_fmt, "yuv420p");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 240);
  EXPECT_EQ(v.colorspace, "bt709");
  EXPECT_TRUE(v.moov_before_mdat);
  // 6 game seconds at 2x speed: 3 video seconds, 72 frames after the first,
  // then the end held 1.5 s (36 frames).
  EXPECT_EQ(v.frames, 73 + 36);
  EXPECT_NEAR(v.duration, (73 + 36) / 24.0, 1e-3);
  fs::remove(path);
  fs::remove(out);
}

std::string slurp_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The encoder's thread count is the style's, not the machine's: the same
// video, byte for byte, on one core (taskset) and on all of them. libx264's
// automatic count follows the cores, and its bytes follow the count.
TEST(Render, AVideosBytesDoNotDependOnTheCoresItRanOn) {
  const std::string path = write_tiny("cores.m3r", 4);
  const std::string one = temp_path("cores-one.mp4"), all = temp_path("cores-all.mp4");
  const std::string args = " video " + path + " --size 320x240 --fps 24 --quiet -o ";
  const CommandResult a =
      test::run_program("taskset", std::string("-c 0 ") + MICRO3D_RENDER_BINARY + args + one);
  ASSERT_EQ(a.code, 0) << a.err;
  const CommandResult b = render(args + all);
  ASSERT_EQ(b.code, 0) << b.err;
  const std::string x = slurp_bytes(one), y = slurp_bytes(all);
  EXPECT_GT(x.size(), 1000u);
  EXPECT_TRUE(x == y) << "sizes " << x.size() << " and " << y.size();
  for (const std::string& f : {path, one, all}) fs::remove(f);
}

TEST(Render, AStillMatchesTheVideoFrameAtItsTime) {
  const std::string path = write_tiny("still.m3r", 4);
  const std::string video = temp_path("still.mp4"), still = temp_path("still.png");
  const std::string common = " --size 640x360 --fps 30 --speed 4 --crf 12 --quiet";
  ASSERT_EQ(render("video " + path + " -o " + video + common).code, 0);
  ASSERT_EQ(render("video " + path + " --frame 2 -o " + still + common).code, 0);
  // Game time 2 s at 4x speed and 30 fps is video frame 15.
  int w = 0, h = 0;
  std::vector<std::uint8_t> decoded;
  ASSERT_TRUE(decode_frame_rgb(video, 15, w, h, decoded));
  cairo_surface_t* png = cairo_image_surface_create_from_png(still.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(png), w);
  std::vector<std::uint8_t> rgb;
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;
      rgb.insert(rgb.end(), {p[2], p[1], p[0]});
    }
  cairo_surface_destroy(png);
  const double psnr = psnr_rgb(rgb, decoded);
  EXPECT_GT(psnr, 30) << psnr;
  // And not just any frame: the first frame differs more.
  std::vector<std::uint8_t> first;
  ASSERT_TRUE(decode_frame_rgb(video, 0, w, h, first));
  EXPECT_GT(psnr, psnr_rgb(rgb, first));
  fs::remove(path);
  fs::remove(video);
  fs::remove(still);
}

TEST(Render, PlaybackInterpolatesBetweenTicksAndEndsWithTheOutcome) {
  const replay::Replay r = tiny_replay(2.05);
  RenderStyle style = load_style(kStyle);
  Playback playback(r, style);
  EXPECT_NEAR(playback.duration(), 2.0, 1e-12);  // 21 frames at 10 Hz
  // Half way between ticks 3 and 4, the position is half way too.
  const Eigen::Vector3d p = playback.position_at(0, 0.35);
  EXPECT_NEAR(p.x(), (r.frames[3].px[0] + r.frames[4].px[0]) / 2, 1e-9);
  EXPECT_NEAR(p.y(), (r.frames[3].py[0] + r.frames[4].py[0]) / 2, 1e-9);
  EXPECT_TRUE(playback.hud_at(1.99).outcome.empty());
  EXPECT_EQ(playback.hud_at(2.0).outcome, "no winner");
  EXPECT_EQ(playback.hud_at(2.0).alive[0], 1);
}

TEST(Render, GridLayouts) {
  EXPECT_EQ(grid_viewports(2, 1280, 720).size(), 2u);
  EXPECT_EQ(grid_viewports(2, 1280, 720)[1].x, 641);
  EXPECT_EQ(grid_viewports(2, 1280, 720)[1].height, 720);
  const auto four = grid_viewports(4, 1280, 720);
  EXPECT_EQ(four[3].x, 641);
  EXPECT_EQ(four[3].y, 361);
  const auto nine = grid_viewports(9, 1920, 1080);
  EXPECT_EQ(nine[8].x + nine[8].width, 1920);
  EXPECT_EQ(nine[8].y + nine[8].height, 1080);
  EXPECT_THROW(grid_viewports(10, 1280, 720), BadInput);
  // The cells no tile fills: 3 in 2x2 leaves the bottom right, 7 in 3x3 two.
  EXPECT_TRUE(spare_viewports(2, 1280, 720).empty());
  EXPECT_TRUE(spare_viewports(4, 1280, 720).empty());
  const auto three = spare_viewports(3, 1280, 720);
  ASSERT_EQ(three.size(), 1u);
  EXPECT_EQ(three[0].x, four[3].x);
  EXPECT_EQ(three[0].y, four[3].y);
  EXPECT_EQ(three[0].width, four[3].width);
  EXPECT_EQ(spare_viewports(5, 1280, 720).size(), 1u);
  EXPECT_EQ(spare_viewports(7, 1920, 1080).size(), 2u);
}

TEST(Render, CompareLastsAsLongAsTheLongestAndReelAddsItsCards) {
  const std::string a = write_tiny("cmp_a.m3r", 2), b = write_tiny("cmp_b.m3r", 4),
                    c = write_tiny("cmp_c.m3r", 3);
  const std::string out = temp_path("cmp.mp4");
  const std::string common = " --size 480x270 --fps 10 --speed 4 --preset ultrafast --quiet";
  ASSERT_EQ(render("compare " + a + " " + b + " " + c + " -o " + out + common).code, 0);
  // The longest, 4 game seconds at 4x and 10 fps: 10 frames after the first,
  // and 15 holding the end.
  EXPECT_EQ(probe_video(out).frames, 11 + 15);
  EXPECT_EQ(probe_video(out).width, 480);
  // The still of a comparison shows three tiles, and the fourth cell of the
  // 2x2 grid carries the title and legend: never a black tile.
  const std::string still = temp_path("cmp.png");
  ASSERT_EQ(render("compare " + a + " " + b + " " + c + " --frame 1 -o " + still + common).code, 0);
  cairo_surface_t* png = cairo_image_surface_create_from_png(still.c_str());
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  auto brightness = [&](int x0, int y0) {
    long sum = 0;
    for (int y = y0; y < y0 + 80; ++y)
      for (int x = x0; x < x0 + 160; ++x) sum += data[y * stride + 4 * x + 1];
    return sum / (80.0 * 160.0);
  };
  EXPECT_GT(brightness(40, 30), 20);   // tile 1: sky and ground
  EXPECT_GT(brightness(280, 30), 20);  // tile 2
  EXPECT_GT(brightness(40, 170), 20);  // tile 3
  EXPECT_GT(brightness(280, 170), 5);  // no fourth replay: the legend card
  int brightest = 0;                   // its text
  for (int y = 136; y < 270; ++y)
    for (int x = 241; x < 480; ++x)
      brightest = std::max<int>(brightest, data[y * stride + 4 * x + 1]);
  EXPECT_GT(brightest, 150);
  cairo_surface_destroy(png);

  // A reel: 2.5 s title, per replay a 2 s caption and its clip, 2.5 s closing.
  const std::string dir = temp_path("reel");
  fs::create_directories(dir);
  fs::copy_file(a, dir + "/a.m3r");
  fs::copy_file(b, dir + "/b.m3r");
  // The index as `micro3d record` writes it; the captions come from the replays.
  replay::write_replay_index(dir + "/index.json",
                             {"test", {{"a.m3r", 0, "tiny"}, {"b.m3r", 1, "tiny"}}});
  const std::string reel = temp_path("reel.mp4");
  const CommandResult r = render("reel " + dir + " -o " + reel + common);
  ASSERT_EQ(r.code, 0) << r.err;
  // 25 + (20 + 6 + 15) + (20 + 11 + 15) + 25 frames.
  EXPECT_EQ(probe_video(reel).frames, 25 + 41 + 46 + 25);
  for (const auto& f : {a, b, c, out, still, reel}) fs::remove(f);
  fs::remove_all(dir);
}

// `reel --clips`: the reel joined from its replays' rendered clips has the
// drawn reel's frames, and its clip segments decode to the clips' own
// frames (their packets, copied); clips that cannot be joined are refused.
TEST(Render, AReelJoinedFromItsClipsHoldsTheClipsFramesBetweenItsCards) {
  const std::string a = write_tiny("join_a.m3r", 2), b = write_tiny("join_b.m3r", 4);
  const std::string common = " --size 320x180 --fps 10 --speed 4 --preset ultrafast --quiet";
  const std::string dir = temp_path("join");
  fs::create_directories(dir);
  fs::copy_file(a, dir + "/a.m3r", fs::copy_options::overwrite_existing);
  fs::copy_file(b, dir + "/b.m3r", fs::copy_options::overwrite_existing);
  replay::write_replay_index(dir + "/index.json",
                             {"test", {{"a.m3r", 0, "tiny"}, {"b.m3r", 1, "tiny"}}});
  const std::string clip_a = temp_path("join_a.mp4"), clip_b = temp_path("join_b.mp4");
  ASSERT_TRUE(succeeded(render("video " + dir + "/a.m3r -o " + clip_a + common)));
  ASSERT_TRUE(succeeded(render("video " + dir + "/b.m3r -o " + clip_b + common)));
  const std::string joined = temp_path("joined.mp4");
  const CommandResult r =
      render("reel " + dir + " -o " + joined + common + " --clips " + clip_a + " " + clip_b);
  ASSERT_EQ(r.code, 0) << r.err;
  const long frames_a = probe_video(clip_a).frames, frames_b = probe_video(clip_b).frames;
  EXPECT_EQ(frames_a, 6 + 15);
  EXPECT_EQ(frames_b, 11 + 15);
  const VideoInfo info = probe_video(joined);
  EXPECT_EQ(info.frames, 25 + 20 + frames_a + 20 + frames_b + 25);  // the drawn reel's count
  EXPECT_NEAR(info.duration, info.frames / 10.0, 1e-6);
  EXPECT_TRUE(info.moov_before_mdat);
  auto same_frame = [](const std::string& x, int i, const std::string& y, int j) {
    int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
    std::vector<std::uint8_t> f1, f2;
    return decode_frame_rgb(x, i, w1, h1, f1) && decode_frame_rgb(y, j, w2, h2, f2) && f1 == f2;
  };
  const int start_a = 25 + 20, start_b = start_a + static_cast<int>(frames_a) + 20;
  for (int k = 0; k < frames_a; k += 5)
    EXPECT_TRUE(same_frame(joined, start_a + k, clip_a, k)) << "clip a, frame " << k;
  for (int k = 0; k < frames_b; k += 5)
    EXPECT_TRUE(same_frame(joined, start_b + k, clip_b, k)) << "clip b, frame " << k;
  EXPECT_TRUE(same_frame(joined, start_b + frames_b - 1, clip_b, frames_b - 1));
  EXPECT_FALSE(same_frame(joined, start_a - 1, clip_a, 0));  // a caption card before it
  // WebM (VP9) clips join the same way.
  const std::string webm_a = temp_path("join_a.webm"), webm_b = temp_path("join_b.webm"),
                    joined_webm = temp_path("joined.webm");
  ASSERT_TRUE(succeeded(render("video " + dir + "/a.m3r -o " + webm_a +
                               " --size 160x90 --fps 10 --speed 4 --quiet")));
  ASSERT_TRUE(succeeded(render("video " + dir + "/b.m3r -o " + webm_b +
                               " --size 160x90 --fps 10 --speed 4 --quiet")));
  const CommandResult w =
      render("reel " + dir + " -o " + joined_webm +
             " --size 160x90 --fps 10 --speed 4 --quiet --clips " + webm_a + " " + webm_b);
  ASSERT_EQ(w.code, 0) << w.err;
  EXPECT_EQ(probe_video(joined_webm).codec, "vp9");
  EXPECT_EQ(probe_video(joined_webm).frames, 25 + 20 + frames_a + 20 + frames_b + 25);
  EXPECT_TRUE(same_frame(joined_webm, start_b, webm_b, 0));

  auto bad = [&](const std::string& args, const std::string& part) {
    fs::remove(joined);
    const CommandResult e = render(args);
    EXPECT_EQ(e.code, 2) << args << "\n" << e.err;
    EXPECT_EQ(test::lines(e.err), 1) << e.err;
    EXPECT_NE(e.err.find(part), std::string::npos) << e.err;
    EXPECT_FALSE(fs::exists(joined)) << args;
  };
  bad("reel " + dir + " -o " + joined + common + " --clips " + clip_a, "1 clips for the index's 2");
  const std::string big = temp_path("join_big.mp4");
  ASSERT_EQ(render("video " + dir + "/b.m3r -o " + big +
                   " --size 480x270 --fps 10 --speed 4 --preset ultrafast --quiet")
                .code,
            0);
  bad("reel " + dir + " -o " + joined + common + " --clips " + clip_a + " " + big,
      big +
          ": cannot follow the reel's title card (this style's 320x180 at 10 fps) in one "
          "video: its frame size (480x270 against 320x180) differs");
  bad("reel " + dir + " --raw -" + common + " --clips " + clip_a + " " + clip_b, "--clips");
  bad("reel " + dir + " -o " + joined + common + " --clips " + clip_a + " " + webm_b,
      "a clip of another format");
  // No card video left beside the output, whether the join worked or not.
  for (const auto& e : fs::directory_iterator(fs::path(joined).parent_path()))
    EXPECT_EQ(e.path().filename().string().find("joined.mp4.tmp"), std::string::npos) << e.path();
  for (const auto& f : {a, b, clip_a, clip_b, big, joined, webm_a, webm_b, joined_webm})
    fs::remove(f);
  fs::remove_all(dir);
}

// Both sides 3 FVulture + 10 FZealot: each side's vultures in a row at
// altitude 300 and its zealots in a 5 x 2 block at 150, the two sides
// closing from x = 600 and x = 1400 at 10 units/s; the player's first
// zealot dies at 2 s. `reversed` lists the catalog as FZealot, FVulture.
replay::Replay mixed_replay(double seconds, bool reversed = false) {
  replay::Replay r = tiny_replay(seconds);
  r.meta.scenario = "mixed";
  const int vulture = reversed ? 1 : 0, zealot = reversed ? 0 : 1;
  r.meta.types = {{"FVulture", 80, 64, 160, 1.1, 20}, {"FZealot", 160, 40, 15, 1.24, 32}};
  if (reversed) std::swap(r.meta.types[0], r.meta.types[1]);
  r.meta.units.clear();
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 3; ++k) r.meta.units.push_back({vulture, side});
    for (int k = 0; k < 10; ++k) r.meta.units.push_back({zealot, side});
  }
  const int n = static_cast<int>(r.meta.units.size());
  for (replay::Frame& f : r.frames) {
    f.resize(n);
    const double t = f.tick * 0.1;
    for (int i = 0; i < n; ++i) {
      const int side = i / 13, k = i % 13;
      const double dir = side == 0 ? 1 : -1;
      const bool is_vulture = k < 3;
      f.px[i] = 1000 - dir * (400 - 10 * t) + (is_vulture ? 0 : -60 * dir * ((k - 3) / 5));
      f.py[i] = is_vulture ? 800 + 200 * k : 700 + 120 * ((k - 3) % 5);
      f.pz[i] = is_vulture ? 300 : 150;
      f.vx[i] = 10 * dir;
      f.hx[i] = dir;
      f.hp[i] = is_vulture ? 80 : 160;
      f.alive[i] = !(i == 3 && f.tick >= 20);
    }
  }
  r.deaths = {{20, 3}};
  r.summary.alive = {12, 13};
  r.summary.total_hp = {3 * 80 + 10 * 160, 3 * 80 + 10 * 160};
  return r;
}

TEST(Render, EachUnitTypeHasItsMeshOnEitherSideWhateverTheCatalogOrder) {
  RenderStyle style = load_style(kStyle);
  for (bool reversed : {false, true}) {
    const replay::Replay r = mixed_replay(3, reversed);
    Playback playback(r, style);
    SceneFrame scene;
    playback.scene_at(1, scene);
    ASSERT_EQ(scene.units.size(), 26u);
    for (int i = 0; i < 26; ++i) {
      const bool is_vulture = i % 13 < 3;
      EXPECT_EQ(scene.units[i].mesh, is_vulture ? UnitMesh::kDart : UnitMesh::kDiamond)
          << i << (reversed ? " reversed" : "");
      EXPECT_EQ(scene.units[i].size, is_vulture ? 60 : 45) << i;  // configs/render.yaml
      EXPECT_EQ(scene.units[i].side, i / 13);
    }
  }
  // Types the style does not list: the catalog's first a dart, the rest diamonds.
  const std::vector<UnitTypeLook> looks = unit_type_looks(style, {"Wraith", "FVulture", "Probe"});
  ASSERT_EQ(looks.size(), 3u);
  EXPECT_EQ(looks[0].mesh, UnitMesh::kDart);
  EXPECT_EQ(looks[0].size, 40);
  EXPECT_EQ(looks[1].mesh, UnitMesh::kDart);
  EXPECT_EQ(looks[1].size, 60);
  EXPECT_EQ(looks[2].mesh, UnitMesh::kDiamond);
}

TEST(Render, TheHudOfMixedSidesCountsEachType) {
  const replay::Replay r = mixed_replay(3);
  Playback playback(r, load_style(kStyle));
  for (double t : {1.0, 2.5}) {
    const HudState h = playback.hud_at(t);
    EXPECT_TRUE(has_type_legend(h));
    for (int side = 0; side < 2; ++side) {
      ASSERT_EQ(h.types[side].size(), 2u);
      EXPECT_EQ(h.types[side][0].name, "FVulture");
      EXPECT_EQ(h.types[side][0].mesh, UnitMesh::kDart);
      EXPECT_EQ(h.types[side][0].units, 3);
      EXPECT_EQ(h.types[side][0].alive, 3);
      EXPECT_EQ(h.types[side][1].name, "FZealot");
      EXPECT_EQ(h.types[side][1].mesh, UnitMesh::kDiamond);
      EXPECT_EQ(h.types[side][1].units, 10);
      // The player's first zealot dies in tick 20 (2 s).
      EXPECT_EQ(h.types[side][1].alive, side == 0 && t > 2 ? 9 : 10) << t;
    }
    // The player's behaviour, type by type.
    EXPECT_EQ(h.behaviour, "FVulture none, FZealot none");
  }
  // One type a side: no legend, the side's label alone.
  const replay::Replay tiny = tiny_replay(3);
  Playback one(tiny, load_style(kStyle));
  EXPECT_FALSE(has_type_legend(one.hud_at(1)));
  EXPECT_EQ(one.hud_at(1).behaviour, "none");
}

TEST(Render, AMixedReplayRendersToAVideoThatDecodes) {
  const std::string path = temp_path("mixed.m3r"), out = temp_path("mixed.mp4");
  replay::save_replay(path, mixed_replay(4));
  const CommandResult r =
      render("video " + path + " -o " + out + " --size 480x270 --fps 10 --speed 4 --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const VideoInfo v = probe_video(out);
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.width, 480);
  // 4 game seconds at 4x and 10 fps: 10 frames after the first, 15 holding the end.
  EXPECT_EQ(v.frames, 11 + 15);
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  EXPECT_TRUE(decode_frame_rgb(out, 5, w, h, rgb));
  EXPECT_EQ(w, 480);
  // Beside a one-type replay, and in a reel, with the catalog in either order.
  const std::string reversed = temp_path("mixed_reversed.m3r"), tiny = write_tiny("one.m3r", 2);
  replay::save_replay(reversed, mixed_replay(3, true));
  const std::string cmp = temp_path("mixed_cmp.mp4");
  const CommandResult c = render("compare " + path + " " + reversed + " " + tiny + " -o " + cmp +
                                 " --size 480x270 --fps 10 --speed 4 --preset ultrafast --quiet");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(probe_video(cmp).frames, 11 + 15);
  const std::string dir = temp_path("mixed_reel");
  fs::create_directories(dir);
  fs::copy_file(path, dir + "/a.m3r");
  fs::copy_file(tiny, dir + "/b.m3r");
  replay::write_replay_index(dir + "/index.json",
                             {"mixed", {{"a.m3r", 0, "mixed"}, {"b.m3r", 0, "tiny"}}});
  const std::string reel = temp_path("mixed_reel.mp4");
  const CommandResult rr = render("reel " + dir + " -o " + reel +
                                  " --size 480x270 --fps 10 --speed 4 --preset ultrafast --quiet");
  ASSERT_EQ(rr.code, 0) << rr.err;
  // 25 + (20 + 11 + 15) + (20 + 6 + 15) + 25 frames.
  EXPECT_EQ(probe_video(reel).frames, 25 + 46 + 41 + 25);
  for (const auto& f : {path, out, reversed, tiny, cmp, reel}) fs::remove(f);
  fs::remove_all(dir);
}

// A shipped mixed scenario, simulated and recorded by micro3d, rendered: the
// video decodes with the frame count its length gives.
TEST(Render, ARecordedMixedSkirmishRendersToAVideoThatDecodes) {
  const std::string path = temp_path("mixed_sim.m3r"), out = temp_path("mixed_sim.mp4");
  const CommandResult sim =
      test::run("simulate --scenario mixed-clumps --seed 4 --ticks 120 --record " + path);
  ASSERT_EQ(sim.code, 0) << sim.err;
  const replay::Replay r = replay::load_replay(path);
  ASSERT_EQ(r.meta.types.size(), 2u);
  Playback playback(r, load_style(kStyle));
  EXPECT_TRUE(has_type_legend(playback.hud_at(0)));
  const CommandResult v = render("video " + path + " -o " + out +
                                 " --size 320x180 --fps 10 --speed 4 --preset ultrafast --quiet");
  ASSERT_EQ(v.code, 0) << v.err;
  // Game seconds at 4x and 10 fps, the first frame, and 1.5 s held.
  const int frames = static_cast<int>(std::floor(playback.duration() / 4 * 10 + 1e-9)) + 1;
  EXPECT_EQ(probe_video(out).frames, frames + 15);
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  EXPECT_TRUE(decode_frame_rgb(out, frames / 2, w, h, rgb));
  fs::remove(path);
  fs::remove(out);
}

// The software rasteriser (llvmpipe or softpipe) a --verbose run names for
// `backend` on stderr ("micro3d-render: egl: llvmpipe (LLVM ...), OpenGL
// ..."), or "" for any other GL_RENDERER.
std::string software_rasteriser(const std::string& err, const std::string& backend) {
  const std::size_t at = err.find(backend + ": ");
  if (at == std::string::npos) return "";
  const std::string renderer = err.substr(at + backend.size() + 2);
  for (const char* name : {"llvmpipe", "softpipe"})
    if (renderer.rfind(name, 0) == 0) return name;
  return "";
}

// Byte-equal pictures are a promise of one rasteriser behind both back-ends
// (Mesa's software one, as here); a GPU driver behind EGL may round
// differently, and is not compared.
TEST(Render, TheEglBackEndDrawsTheSamePicture) {
  const std::string path = write_tiny("egl.m3r", 2);
  const std::string a = temp_path("osmesa.png"), b = temp_path("egl.png");
  const std::string common = " --frame 1 --size 320x180 --quiet --verbose";
  const CommandResult o = render("video " + path + " -o " + a + common + " --gl osmesa");
  ASSERT_EQ(o.code, 0) << o.err;
  const CommandResult e = render("video " + path + " -o " + b + common + " --gl egl");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.err.find("egl: "), std::string::npos) << e.err;
  const std::string rasteriser = software_rasteriser(o.err, "osmesa");
  if (rasteriser.empty() || software_rasteriser(e.err, "egl") != rasteriser) {
    for (const auto& f : {path, a, b}) fs::remove(f);
    GTEST_SKIP() << "not one Mesa software rasteriser behind both:\n" << o.err << e.err;
  }
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), std::istreambuf_iterator<char>());
  const std::string sb((std::istreambuf_iterator<char>(fb)), std::istreambuf_iterator<char>());
  EXPECT_EQ(sa, sb);
  for (const auto& f : {path, a, b}) fs::remove(f);
}

TEST(Render, WithoutOsmesaAutoFallsBackToEgl) {
  const std::string path = write_tiny("fallback.m3r", 1);
  const std::string out = temp_path("fallback.png");
  const std::string args =
      "video " + path + " --frame 0.5 --size 160x90 --quiet --verbose -o " + out;
  const std::string no_osmesa = "MICRO3D_OSMESA_LIBRARY=/no/such/libOSMesa.so ";
  const CommandResult automatic = test::run_program(no_osmesa + MICRO3D_RENDER_BINARY, args);
  EXPECT_EQ(automatic.code, 0) << automatic.err;
  EXPECT_NE(automatic.err.find("egl: "), std::string::npos) << automatic.err;
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
  const CommandResult forced =
      test::run_program(no_osmesa + MICRO3D_RENDER_BINARY, args + " --gl osmesa");
  EXPECT_EQ(forced.code, 1);
  EXPECT_NE(forced.err.find("libOSMesa is not installed"), std::string::npos) << forced.err;
  EXPECT_FALSE(fs::exists(out));
  const CommandResult normal = render(args);
  EXPECT_NE(normal.err.find("osmesa: "), std::string::npos) << normal.err;
  fs::remove(out);
  fs::remove(path);
}

TEST(Render, BadInputIsOneLineExitTwoAndLeavesNothing) {
  const std::string path = write_tiny("bad.m3r", 2);
  const std::string out = temp_path("bad.mp4");
  auto bad = [&](const std::string& args, const std::string& part) {
    const CommandResult r = render(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(test::lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  bad("video /no/such.m3r -o " + out, "/no/such.m3r: cannot open");
  const std::string cut = temp_path("cut.m3r");
  fs::copy_file(path, cut);
  fs::resize_file(cut, 200);
  bad("video " + cut + " -o " + out, "byte offset");
  bad("video " + path + " -o /no/such/dir/x.mp4", "/no/such/dir");
  bad("video " + path + " -o " + out + " --size 641x360", "even");
  bad("video " + path + " -o " + out + " --size 100000x100000", "7680x4320");
  bad("video " + path + " -o " + out + " --size big", "WIDTHxHEIGHT");
  bad("video " + path + " -o " + out + " --camera sideways", "--camera");
  bad("video " + path + " -o " + out + " --follow 7", "units 0 to 1");
  bad("video " + path, "choose one output");
  bad("compare " + path + " -o " + out, "REPLAYS");
  bad("reel /no/such/index.json -o " + out, "cannot open");
  bad("frobnicate", "unknown command");
  const std::string style = temp_path("style.yaml");
  std::ofstream(style) << "video:\n  widht: 1280\n";
  bad("video " + path + " -o " + out + " --style " + style, "video.widht: unknown key");
  // A mesh is one of the meshes the renderer has, never a silent diamond.
  std::ofstream(style) << "unit_types:\n  FVulture: {mesh: cube}\n";
  bad("video " + path + " -o " + out + " --style " + style,
      style + ":2:20: unit_types.FVulture.mesh: 'cube' is not one of: dart, diamond");
  std::ofstream(style) << "camera:\n  mode: sideways\n";
  bad("video " + path + " -o " + out + " --style " + style,
      style +
          ":2:9: camera.mode: 'sideways' is not one of: director, auto, orbit, top, side, iso, "
          "follow");
  for (const auto& f : {path, cut, style}) fs::remove(f);
  // No temporary left next to the output either.
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().find(fs::path(out).filename().string() + ".tmp"),
              std::string::npos);
}

}  // namespace
}  // namespace micro3d::render

namespace micro3d::render {
namespace {

replay::Metadata reel_meta(const std::string& opponent_controller, int zealots, bool member) {
  replay::Metadata m;
  m.types = {{"FVulture", 80, 64, 160, 1.5, 20}, {"FZealot", 100, 40, 40, 1.4, 16}};
  m.units = {{0, 0}};
  for (int k = 0; k < zealots; ++k) m.units.push_back({1, 1});
  m.sides = {replay::SideInfo{"player", "chromosome", "", ""},
             replay::SideInfo{"opponent", opponent_controller, "", ""}};
  m.member.present = member;
  return m;
}

// The reel's closing card says how the file it closes is encoded.
TEST(ReelClosing, NamesTheEncodingOfEachFormat) {
  EXPECT_EQ(encoding_of(video_format_of("a.mp4")), "H.264 (libx264)");
  EXPECT_EQ(encoding_of(video_format_of("a.WEBM")), "VP9 (libvpx-vp9)");
  EXPECT_EQ(encoding_of(video_format_of("a.gif")), "GIF (a palette per clip, dithered)");
  EXPECT_EQ(encoding_of(video_format_of("a.webp")), "animated WebP (libwebp)");
}

// The title card names what the reel really holds: whom its members played.
TEST(ReelTitle, NamesTheOpponentsTheReplaysHold) {
  replay::ReplayIndex index{"run", {{"a.m3r", 0, "s"}, {"b.m3r", 0, "s"}}};
  const replay::Metadata base = reel_meta("baseline", 30, true);
  std::vector<std::string> lines = reel_title_lines(index, {&base, &base});
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "Pareto-front members evolved by NSGA-II");
  EXPECT_EQ(lines[1], "2 skirmishes, damage done and survival");
  EXPECT_EQ(lines[2], "against 30 FZealots: baseline AI");
  // Co-evolved opponents, and a plain replay among members.
  const replay::Metadata evolved = reel_meta("chromosome", 30, false);
  lines = reel_title_lines(index, {&base, &evolved});
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "Skirmish replays");
  EXPECT_EQ(lines[3], "and 30 FZealots: evolved chromosome");
  // A member on side 1 played side 0.
  index.replays = {{"c.m3r", 1, "s"}};
  lines = reel_title_lines(index, {&evolved});
  EXPECT_EQ(lines.back(), "against 1 FVulture: evolved chromosome");
  // A labelled side is named by its label.
  replay::Metadata labelled = reel_meta("chromosome", 30, true);
  labelled.sides[1].label = "co-evolved champion 8 of generation 74";
  index.replays = {{"d.m3r", 0, "s"}};
  lines = reel_title_lines(index, {&labelled});
  EXPECT_EQ(lines.back(), "against 30 FZealots: co-evolved champion 8 of generation 74");
}

}  // namespace
}  // namespace micro3d::render
