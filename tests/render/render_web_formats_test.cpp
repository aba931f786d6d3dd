// micro3d-render's web formats end to end (issue 15): `video -o` with .mp4,
// .webm, .gif and .webp, each decoded back (codec, size, frame count), the
// GIF and WebP defaults (480 px wide, 15 fps) and their overrides, unknown
// extensions refused; and every format played in headless Chromium: a page
// holding them in <video> and <img> elements is loaded with --dump-dom, its
// script waiting until each video has a decoded frame (readyState >= 2) and
// each image has decoded (HTMLImageElement.decode()), then writing what it
// found into the page as JSON. Skipped when Chromium is not installed
// (scripts/setup --test installs it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "render/compositor.hpp"
#include "render/style.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"
#include "tests/render/two_unit_replay.hpp"
#include "tests/render/video_probe.hpp"
#include "tests/render/webp_probe.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;

const std::string kStyle = MICRO3D_TEST_CONFIG_DIR "/render.yaml";

test::CommandResult render(const std::string& args) {
  return test::run_program(MICRO3D_RENDER_BINARY, args);
}

// A vulture circling a standing zealot for `seconds` of game time at 10 Hz.
replay::Replay circling(double seconds) {
  return test::two_unit_replay("web-formats", seconds, {2000, 2000, 500},
                               [](int t, replay::Frame& f) {
                                 const double a = 0.05 * t;
                                 f.px[0] = 1000 + 150 * std::cos(a);
                                 f.py[0] = 1000 + 150 * std::sin(a), f.pz[0] = 200;
                                 f.hx[0] = -std::sin(a), f.hy[0] = std::cos(a), f.hz[0] = 0;
                                 f.px[1] = 1400, f.py[1] = 1000, f.pz[1] = 200;
                                 f.hx[1] = -1, f.hy[1] = 0, f.hz[1] = 0;
                               });
}

class RenderWebFormats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("micro3d-render-web-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    replay_ = (dir_ / "circling.m3r").string();
    replay::save_replay(replay_, circling(6));
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  // Video frames the replay makes at `fps` (and the style's speed and hold).
  static int frames_at(int fps) {
    RenderStyle style = load_style(kStyle);
    style.fps = fps;
    return load_clip(replay_, style)->total();
  }

  static fs::path dir_;
  static std::string replay_;
};
fs::path RenderWebFormats::dir_;
std::string RenderWebFormats::replay_;

TEST_F(RenderWebFormats, EachExtensionGivesItsCodecAtTheStyleSize) {
  const std::map<std::string, std::string> codecs = {{"mp4", "h264"}, {"webm", "vp9"}};
  for (const auto& [ext, codec] : codecs) {
    const std::string out = path("video." + ext);
    const test::CommandResult r = render("video " + replay_ + " -o " + out + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    const VideoInfo info = probe_video(out);
    EXPECT_EQ(info.codec, codec);
    EXPECT_EQ(info.width, 1280);
    EXPECT_EQ(info.height, 720);
    EXPECT_EQ(info.frames, frames_at(30)) << ext;
    EXPECT_NEAR(info.fps, 30, 1e-9);
  }
}

TEST_F(RenderWebFormats, GifAndWebpDefaultTo480PixelsAt15Fps) {
  const std::string gif = path("default.gif"), webp = path("default.webp");
  for (const std::string& out : {gif, webp}) {
    const test::CommandResult r = render("video " + replay_ + " -o " + out + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const VideoInfo info = probe_video(gif);
  EXPECT_EQ(info.codec, "gif");
  EXPECT_EQ(info.width, 480);
  EXPECT_EQ(info.height, 270);  // the style's 16:9
  EXPECT_EQ(info.frames, frames_at(15));
  const WebpAnimation a = read_webp_animation(webp);
  EXPECT_EQ(a.canvas_width, 480);
  EXPECT_EQ(a.canvas_height, 270);
  // libwebp folds a frame identical to the one before into its duration, so
  // the held end is one frame; the total time is the clip's.
  RenderStyle style = load_style(kStyle);
  style.fps = 15;
  const auto clip = load_clip(replay_, style);
  int ms = 0;
  for (const WebpFrame& f : a.frames) ms += f.duration_ms;
  EXPECT_NEAR(ms, 1000.0 * clip->total() / 15, 2 * 67);
  EXPECT_GE(static_cast<int>(a.frames.size()), clip->frames);
  EXPECT_LE(static_cast<int>(a.frames.size()), clip->total());
}

TEST_F(RenderWebFormats, SizeFpsAndSpeedApplyToEveryFormat) {
  for (const std::string ext : {"mp4", "webm", "gif"}) {
    const std::string out = path("small." + ext);
    const test::CommandResult r =
        render("video " + replay_ + " -o " + out + " --size 320x180 --fps 10 --speed 8 --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    RenderStyle style = load_style(kStyle);
    style.fps = 10, style.speed = 8;
    const VideoInfo info = probe_video(out);
    EXPECT_EQ(info.width, 320) << ext;
    EXPECT_EQ(info.height, 180) << ext;
    EXPECT_EQ(info.frames, load_clip(replay_, style)->total()) << ext;
  }
  const std::string webp = path("small.webp");
  ASSERT_EQ(render("video " + replay_ + " -o " + webp + " --size 320x180 --quiet").code, 0);
  EXPECT_EQ(read_webp_animation(webp).canvas_width, 320);
}

TEST_F(RenderWebFormats, AnUnknownExtensionIsOneLineAndExit2) {
  for (const std::string name : {"clip.avi", "clip", "clip.mkv"}) {
    const test::CommandResult r = render("video " + replay_ + " -o " + path(name) + " --quiet");
    EXPECT_EQ(r.code, 2) << name;
    EXPECT_EQ(test::lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(".mp4, .webm, .gif or .webp"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(fs::exists(path(name)));
  }
  // libx264's options are refused for the other formats rather than ignored.
  const test::CommandResult r =
      render("video " + replay_ + " -o " + path("x.webm") + " --preset veryfast --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--preset"), std::string::npos) << r.err;
}

// Chromium's path, or empty.
std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const std::string probe = std::string("command -v ") + name + " >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return name;
  }
  return "";
}

TEST_F(RenderWebFormats, EveryFormatPlaysInHeadlessChromium) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup --test)";
  for (const std::string ext : {"mp4", "webm", "gif", "webp"}) {
    const test::CommandResult r = render("video " + replay_ + " -o " + path("play." + ext) +
                                         " --size 320x180 --fps 10 --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // A control: a damaged file must be reported as not playing.
  fs::copy_file(path("play.webm"), path("broken.webm"));
  fs::resize_file(path("broken.webm"), 200);
  std::ofstream(path("page.html")) << R"(<!doctype html><html><body>
<video id="mp4" src="play.mp4" muted preload="auto"></video>
<video id="webm" src="play.webm" muted preload="auto"></video>
<video id="broken" src="broken.webm" muted preload="auto"></video>
<img id="gif" src="play.gif"><img id="webp" src="play.webp">
<pre id="result">pending</pre>
<script>
function video(id) {
  const v = document.getElementById(id);
  return new Promise(resolve => {
    const done = () => resolve({id, ready: v.readyState, width: v.videoWidth,
                                height: v.videoHeight, duration: v.duration,
                                error: v.error ? v.error.code : 0});
    if (v.readyState >= 2) done();
    else { v.addEventListener("loadeddata", done); v.addEventListener("error", done); }
  });
}
function image(id) {
  const i = document.getElementById(id);
  const info = ok => ({id, decoded: ok, width: i.naturalWidth, height: i.naturalHeight});
  return i.decode().then(() => info(true), () => info(false));
}
Promise.all([video("mp4"), video("webm"), video("broken"), image("gif"), image("webp")])
  .then(r => { document.getElementById("result").textContent = JSON.stringify(r); });
</script></body></html>
)";
  const std::string command = chromium +
                              " --headless --no-sandbox --disable-gpu --mute-audio"
                              " --user-data-dir=" +
                              path("chromium-profile") +
                              " --virtual-time-budget=30000 --dump-dom file://" +
                              path("page.html") + " 2>/dev/null";
  const test::CommandResult r = test::run_program("timeout 120 " + command, "");
  const std::size_t begin = r.out.find("<pre id=\"result\">");
  ASSERT_NE(begin, std::string::npos) << r.out;
  const std::size_t json_begin = begin + std::string("<pre id=\"result\">").size();
  const std::string text = r.out.substr(json_begin, r.out.find("</pre>", json_begin) - json_begin);
  ASSERT_NE(text, "pending") << "the page's script never finished";
  std::map<std::string, nlohmann::json> seen;
  for (const auto& item : nlohmann::json::parse(text)) seen[item["id"]] = item;
  const double seconds = frames_at(10) / 10.0;
  for (const std::string id : {"mp4", "webm"}) {
    EXPECT_GE(seen[id]["ready"].get<int>(), 2) << id << ": no decoded frame";
    EXPECT_EQ(seen[id]["error"].get<int>(), 0) << id;
    EXPECT_EQ(seen[id]["width"].get<int>(), 320) << id;
    EXPECT_EQ(seen[id]["height"].get<int>(), 180) << id;
    EXPECT_NEAR(seen[id]["duration"].get<double>(), seconds, 0.15) << id;
  }
  for (const std::string id : {"gif", "webp"}) {
    EXPECT_TRUE(seen[id]["decoded"].get<bool>()) << id;
    EXPECT_EQ(seen[id]["width"].get<int>(), 320) << id;
    EXPECT_EQ(seen[id]["height"].get<int>(), 180) << id;
  }
  EXPECT_LT(seen["broken"]["ready"].get<int>(), 2) << "the damaged control played";
}

}  // namespace
}  // namespace micro3d::render
