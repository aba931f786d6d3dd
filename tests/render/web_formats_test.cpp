// The web formats' sinks (WebM, GIF, animated WebP): what they write is read
// back with libavformat/libavcodec (WebP by its chunks, each frame decoded by
// libavcodec) and compared with what went in.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "render/frame_sink.hpp"
#include "render/render_error.hpp"
#include "tests/render/synthetic_frame.hpp"
#include "tests/render/video_probe.hpp"
#include "tests/render/webp_probe.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;

VideoSettings settings(int w, int h, int fps) {
  VideoSettings s;
  s.width = w, s.height = h, s.fps = fps;
  return s;
}

// A GIF's blocks, walked by the GIF89a specification: the logical screen's
// global colour table, and how many images carry a local one and how many
// of those differ from the global.
struct GifTables {
  std::vector<std::uint8_t> global;
  int images = 0, local = 0, local_differing = 0;
};

GifTables gif_tables(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), {});
  GifTables t;
  if (b.size() < 13 || std::string(b.begin(), b.begin() + 6) != "GIF89a") return t;
  std::size_t at = 13;
  if (b[10] & 0x80) {
    const std::size_t size = 3u << ((b[10] & 7) + 1);
    t.global.assign(b.begin() + at, b.begin() + at + size);
    at += size;
  }
  auto skip_sub_blocks = [&] {
    while (at < b.size() && b[at] != 0) at += 1 + b[at];
    ++at;
  };
  while (at < b.size() && b[at] != 0x3B) {  // trailer
    if (b[at] == 0x21) {                    // extension: label, then sub-blocks
      at += 2;
      skip_sub_blocks();
    } else if (b[at] == 0x2C && at + 10 <= b.size()) {  // image descriptor
      ++t.images;
      const std::uint8_t flags = b[at + 9];
      at += 10;
      if (flags & 0x80) {
        const std::size_t size = 3u << ((flags & 7) + 1);
        ++t.local;
        t.local_differing += size != t.global.size() ||
                             !std::equal(t.global.begin(), t.global.end(), b.begin() + at);
        at += size;
      }
      ++at;  // LZW minimum code size
      skip_sub_blocks();
    } else {
      break;  // damaged
    }
  }
  return t;
}

class WebFormatsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("micro3d-web-formats-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::set<std::string> listing() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      names.insert(entry.path().filename().string());
    return names;
  }
  // Writes `frames` synthetic frames to `name`, checking that the file
  // appears only when finished and leaves no temporary.
  std::string write(const std::string& name, const VideoSettings& s, int frames) {
    const std::string out = path(name);
    {
      auto sink = make_video_sink(out, s);
      for (int t = 0; t < frames; ++t) sink->consume(synthetic_frame(s.width, s.height, t));
      EXPECT_FALSE(fs::exists(out)) << "the file appears only when complete";
      sink->finish();
    }
    EXPECT_EQ(listing(), std::set<std::string>{name}) << "no temporary left";
    return out;
  }

  fs::path dir_;
};

TEST_F(WebFormatsTest, WebmIsVp9AndDecodesBack) {
  const VideoSettings s = settings(320, 240, 24);
  const std::string out = write("out.webm", s, 36);
  const VideoInfo info = probe_video(out);
  EXPECT_EQ(info.codec, "vp9");
  EXPECT_EQ(info.pix_fmt, "yuv420p");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_EQ(info.frames, 36);
  EXPECT_NEAR(info.fps, 24, 1e-9);
  // WebM's timestamps are milliseconds: 1/24 s is 41 or 42 of them.
  EXPECT_NEAR(info.packet_duration, 1.5, 36 * 1e-3);
  EXPECT_EQ(info.color_primaries, "bt709");
  EXPECT_EQ(info.colorspace, "bt709");
  EXPECT_EQ(info.color_range, "tv");
  for (int index : {0, 20, 35}) {
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgb;
    ASSERT_TRUE(decode_frame_rgb(out, index, w, h, rgb)) << "frame " << index;
    ASSERT_EQ(w, 320);
    ASSERT_EQ(h, 240);
    EXPECT_GT(psnr_rgb(rgb, to_rgb(synthetic_frame(w, h, index))), 33.0) << "frame " << index;
  }
}

TEST_F(WebFormatsTest, GifHasOnePaletteForTheClipAndDecodesBack) {
  const VideoSettings s = settings(240, 160, 15);
  const std::string out = write("out.gif", s, 20);
  const VideoInfo info = probe_video(out);
  EXPECT_EQ(info.codec, "gif");
  EXPECT_EQ(info.width, 240);
  EXPECT_EQ(info.height, 160);
  EXPECT_EQ(info.frames, 20);
  // GIF counts in hundredths of a second: 1/15 s is 6 or 7 of them.
  EXPECT_NEAR(info.duration, 20.0 / 15, 0.02);
  const GifTables tables = gif_tables(out);
  EXPECT_EQ(tables.global.size(), 768u) << "one palette of 256 entries, in the header";
  EXPECT_EQ(tables.images, 20);
  // libavcodec repeats the palette in the first image; no image has another.
  EXPECT_LE(tables.local, 1);
  EXPECT_EQ(tables.local_differing, 0) << "every frame has the clip's palette";
  for (int index : {0, 9, 19}) {
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgb;
    ASSERT_TRUE(decode_frame_rgb(out, index, w, h, rgb)) << "frame " << index;
    ASSERT_EQ(w, 240);
    ASSERT_EQ(h, 160);
    // 255 colours for gradients in all three channels, a hard case: the
    // sink (palettegen, paletteuse without dither) makes 28.4 dB of these 20
    // frames on average (27.4 at worst); paletteuse's default dither made
    // 24.7 (21.7), micro3d's former hand-written median cut 24.8 (21.9).
    EXPECT_GT(psnr_rgb(rgb, to_rgb(synthetic_frame(w, h, index))), 24.0) << "frame " << index;
  }
}

// Where the source does not change, neither does the GIF: the dither does
// not shimmer, and the unchanged pixels cost (almost) nothing.
TEST_F(WebFormatsTest, GifKeepsAStillBackgroundStill) {
  const int w = 240, h = 160, frames = 12;
  const Image background = synthetic_frame(w, h, 0);
  auto frame_at = [&](int t) {
    Image f = background;
    for (int y = 10; y < 30; ++y)
      for (int x = 10 + 8 * t; x < 30 + 8 * t; ++x) {
        std::uint8_t* p = f.row(y) + 4 * x;
        p[0] = 255, p[1] = 255, p[2] = 255;
      }
    return f;
  };
  auto write_gif = [&](const std::string& name, int count) {
    auto sink = make_video_sink(path(name), settings(w, h, 15));
    for (int t = 0; t < count; ++t) sink->consume(frame_at(t));
    sink->finish();
    return path(name);
  };
  const std::string out = write_gif("still.gif", frames);
  const std::string one = write_gif("one.gif", 1);
  std::vector<std::uint8_t> first, later;
  int dw = 0, dh = 0;
  ASSERT_TRUE(decode_frame_rgb(out, 1, dw, dh, first));
  ASSERT_TRUE(decode_frame_rgb(out, frames - 1, dw, dh, later));
  // Rows 40 and below are never touched by the moving square.
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(w);
  const std::vector<std::uint8_t> a(first.begin() + 40 * row_bytes, first.end());
  const std::vector<std::uint8_t> b(later.begin() + 40 * row_bytes, later.end());
  EXPECT_TRUE(a == b) << "the still part of the picture changed between frames";
  EXPECT_GT(psnr_rgb(later, to_rgb(frame_at(frames - 1))), 30.0);
  // The first frame is the whole picture; each later one about the 28 x 20
  // pixels that changed, not a re-dithered background.
  EXPECT_LT(fs::file_size(out), fs::file_size(one) + (frames - 1) * 1500u);
}

TEST_F(WebFormatsTest, WebpIsAnimatedLoopsAndDecodesBack) {
  const VideoSettings s = settings(320, 240, 15);
  const std::string out = write("out.webp", s, 12);
  const WebpAnimation a = read_webp_animation(out);
  EXPECT_TRUE(a.animated);
  EXPECT_EQ(a.canvas_width, 320);
  EXPECT_EQ(a.canvas_height, 240);
  EXPECT_EQ(a.loop_count, 0) << "loops for ever";
  ASSERT_EQ(a.frames.size(), 12u);
  int total_ms = 0;
  for (const WebpFrame& f : a.frames) {
    total_ms += f.duration_ms;
    EXPECT_EQ(f.codec, "VP8 ") << "lossy";
    EXPECT_LE(f.x + f.width, 320);
    EXPECT_LE(f.y + f.height, 240);
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgb;
    EXPECT_TRUE(decode_webp_frame_rgb(f, w, h, rgb));
    EXPECT_EQ(w, f.width);
    EXPECT_EQ(h, f.height);
  }
  EXPECT_NEAR(total_ms, 800, 12) << "12 frames at 15 per second";
  // The first frame covers the canvas: compare it with what went in.
  ASSERT_EQ(a.frames[0].width, 320);
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  ASSERT_TRUE(decode_webp_frame_rgb(a.frames[0], w, h, rgb));
  EXPECT_GT(psnr_rgb(rgb, to_rgb(synthetic_frame(320, 240, 0))), 28.0);
}

TEST_F(WebFormatsTest, TheExtensionChoosesTheFormatWhateverItsCase) {
  const std::string out = write("OUT.GIF", settings(64, 48, 10), 3);
  EXPECT_EQ(probe_video(out).codec, "gif");
  fs::remove(out);
  EXPECT_EQ(probe_video(write("clip.WebM", settings(64, 48, 10), 3)).codec, "vp9");
}

TEST_F(WebFormatsTest, AnUnknownExtensionIsBadInputAndWritesNothing) {
  for (const std::string name : {"out.avi", "out", "out.mp4.txt", "out.jpeg"}) {
    try {
      make_video_sink(path(name), settings(64, 48, 10));
      ADD_FAILURE() << "no BadInput for " << name;
    } catch (const BadInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find(".mp4, .webm, .gif or .webp"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
    }
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(WebFormatsTest, ABadSizeOrRateIsBadInputInEveryFormat) {
  for (const std::string name : {"a.webm", "a.gif", "a.webp"}) {
    EXPECT_THROW(make_video_sink(path(name), settings(321, 240, 15)), BadInput) << name;
    EXPECT_THROW(make_video_sink(path(name), settings(8, 8, 15)), BadInput) << name;
    EXPECT_THROW(make_video_sink(path(name), settings(320, 240, 0)), BadInput) << name;
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(WebFormatsTest, DestroyedBeforeFinishLeavesNothing) {
  for (const std::string name : {"a.webm", "a.gif", "a.webp"}) {
    auto sink = make_video_sink(path(name), settings(64, 48, 10));
    for (int t = 0; t < 4; ++t) sink->consume(synthetic_frame(64, 48, t));
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(WebFormatsTest, AFrameOfAnotherSizeFailsAndLeavesNothing) {
  for (const std::string name : {"a.webm", "a.gif", "a.webp"}) {
    auto sink = make_video_sink(path(name), settings(64, 48, 10));
    EXPECT_THROW(sink->consume(synthetic_frame(80, 48, 0)), RenderFailure) << name;
  }
  EXPECT_TRUE(listing().empty());
}

}  // namespace
}  // namespace micro3d::render
