// The frame sinks: what they write is read back with libavformat and cairo,
// independently of how it was written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <cairo.h>

extern "C" {
#include <libavutil/log.h>
}

#include "render/frame_sink.hpp"
#include "render/render_error.hpp"
#include "tests/render/synthetic_frame.hpp"
#include "tests/render/video_probe.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;

// libx264 reports its settings and statistics at the info level.
const int kQuietLibav = [] {
  av_log_set_level(AV_LOG_WARNING);
  return 0;
}();

std::vector<std::uint8_t> read_all(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::vector<std::uint8_t> bytes;
  for (int c; (c = std::fgetc(file)) != EOF;) bytes.push_back(static_cast<std::uint8_t>(c));
  return bytes;
}

// Each test writes into a folder of its own, so "nothing left behind" is a
// listing of that folder.
class FrameSinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("micro3d-frame-sink-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::set<std::string> listing(const std::string& sub = "") const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / sub)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  // Encodes `frames` synthetic frames and checks everything the container says.
  void check_mp4(const VideoSettings& settings, int frames, int padding,
                 const std::vector<int>& frames_to_compare) {
    const std::string out = path("out.mp4");
    {
      auto sink = make_mp4_sink(out, settings);
      for (int t = 0; t < frames; ++t) {
        sink->consume(synthetic_frame(settings.width, settings.height, t, padding));
      }
      EXPECT_FALSE(fs::exists(out)) << "the file appears only when complete";
      sink->finish();
    }
    EXPECT_EQ(listing(), std::set<std::string>{"out.mp4"}) << "no temporary left";

    const VideoInfo info = probe_video(out);
    EXPECT_EQ(info.codec, "h264");
    EXPECT_EQ(info.pix_fmt, "yuv420p");
    EXPECT_EQ(info.width, settings.width);
    EXPECT_EQ(info.height, settings.height);
    EXPECT_EQ(info.frames, frames);
    const double seconds = static_cast<double>(frames) / settings.fps;
    EXPECT_NEAR(info.duration, seconds, 1e-3);
    EXPECT_NEAR(info.packet_duration, seconds, 1e-3);
    EXPECT_NEAR(info.fps, settings.fps, 1e-9);
    EXPECT_EQ(info.color_primaries, "bt709");
    EXPECT_EQ(info.color_trc, "bt709");
    EXPECT_EQ(info.colorspace, "bt709");
    EXPECT_EQ(info.color_range, "tv");
    EXPECT_TRUE(info.moov_before_mdat);

    for (int index : frames_to_compare) {
      int w = 0, h = 0;
      std::vector<std::uint8_t> rgb;
      ASSERT_TRUE(decode_frame_rgb(out, index, w, h, rgb)) << "frame " << index;
      EXPECT_EQ(w, settings.width);
      EXPECT_EQ(h, settings.height);
      const double psnr = psnr_rgb(rgb, to_rgb(synthetic_frame(w, h, index)));
      EXPECT_GT(psnr, 35.0) << "frame " << index;
    }
  }

  void expect_bad_mp4(const VideoSettings& settings, const std::string& named) {
    const std::string out = path("out.mp4");
    try {
      make_mp4_sink(out, settings);
      ADD_FAILURE() << "no BadInput for " << named;
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
    EXPECT_TRUE(listing().empty()) << named;
  }

  fs::path dir_;
};

VideoSettings settings(int w, int h, int fps, const std::string& preset = "veryfast") {
  VideoSettings s;
  s.width = w;
  s.height = h;
  s.fps = fps;
  s.crf = 18;
  s.preset = preset;
  return s;
}

TEST_F(FrameSinkTest, Mp4At720p30) {
  check_mp4(settings(1280, 720, 30), 30, 0, {0, 17, 29});
}

TEST_F(FrameSinkTest, Mp4At240p24FromPaddedRows) {
  check_mp4(settings(320, 240, 24, "medium"), 48, 64, {10, 47});
}

TEST_F(FrameSinkTest, Mp4OddOrAbsurdSizeIsBadInput) {
  expect_bad_mp4(settings(321, 240, 30), "321x240");
  expect_bad_mp4(settings(320, 241, 30), "320x241");
  expect_bad_mp4(settings(7682, 4320, 30), "7682x4320");
  expect_bad_mp4(settings(7680, 4322, 30), "7680x4322");
  expect_bad_mp4(settings(14, 16, 30), "14x16");
  expect_bad_mp4(settings(0, 0, 30), "0x0");
}

TEST_F(FrameSinkTest, Mp4UnknownPresetOrCrfIsBadInput) {
  expect_bad_mp4(settings(320, 240, 30, "superduperfast"), "superduperfast");
  VideoSettings s = settings(320, 240, 30);
  s.crf = 52;
  expect_bad_mp4(s, "crf 52");
  s = settings(320, 240, 0);
  expect_bad_mp4(s, "frame rate 0");
}

TEST_F(FrameSinkTest, Mp4UnwritablePathIsBadInput) {
  std::fclose(std::fopen(path("blocker").c_str(), "w"));
  // A regular file in the way stops root as well as anyone else.
  for (const std::string& out : {path("blocker/out.mp4"), path("missing/out.mp4")}) {
    EXPECT_THROW(make_mp4_sink(out, settings(320, 240, 30)), BadInput) << out;
  }
  EXPECT_EQ(listing(), std::set<std::string>{"blocker"});
  fs::create_directory(path("folder"));
  EXPECT_THROW(make_mp4_sink(path("folder"), settings(320, 240, 30)), BadInput);
  EXPECT_EQ(listing(), (std::set<std::string>{"blocker", "folder"}));
}

TEST_F(FrameSinkTest, Mp4DestroyedBeforeFinishLeavesNothing) {
  {
    auto sink = make_mp4_sink(path("out.mp4"), settings(320, 240, 30));
    for (int t = 0; t < 5; ++t) sink->consume(synthetic_frame(320, 240, t));
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(FrameSinkTest, Mp4FrameOfAnotherSizeFailsAndLeavesNothing) {
  {
    auto sink = make_mp4_sink(path("out.mp4"), settings(320, 240, 30));
    EXPECT_THROW(sink->consume(synthetic_frame(640, 480, 0)), RenderFailure);
  }
  EXPECT_TRUE(listing().empty());
}

// The pixel at (x, y) of a PNG read back with cairo, as B G R A bytes.
std::vector<std::uint8_t> png_pixel(const std::string& file, int x, int y, int& w, int& h) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(file.c_str());
  std::vector<std::uint8_t> pixel;
  if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS) {
    w = cairo_image_surface_get_width(surface);
    h = cairo_image_surface_get_height(surface);
    const unsigned char* p =
        cairo_image_surface_get_data(surface) + y * cairo_image_surface_get_stride(surface) + 4 * x;
    pixel.assign(p, p + 4);
  }
  cairo_surface_destroy(surface);
  return pixel;
}

TEST_F(FrameSinkTest, PngStillIsTheFirstFrame) {
  const std::string out = path("still.png");
  {
    auto sink = make_png_still_sink(out);
    sink->consume(synthetic_frame(64, 48, 0, 12));
    sink->consume(synthetic_frame(64, 48, 5));
    EXPECT_FALSE(fs::exists(out));
    sink->finish();
  }
  EXPECT_EQ(listing(), std::set<std::string>{"still.png"});
  const Image first = synthetic_frame(64, 48, 0, 12);
  for (const auto& [x, y] : {std::pair{3, 5}, std::pair{63, 47}, std::pair{24, 20}}) {
    int w = 0, h = 0;
    const std::vector<std::uint8_t> pixel = png_pixel(out, x, y, w, h);
    ASSERT_EQ(pixel.size(), 4u) << "not a PNG cairo can read";
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
    const std::uint8_t* expected = first.row(y) + 4 * x;
    EXPECT_EQ(pixel, std::vector<std::uint8_t>(expected, expected + 4)) << x << "," << y;
  }
}

TEST_F(FrameSinkTest, PngStillWithoutFrameFailsAndLeavesNothing) {
  {
    auto sink = make_png_still_sink(path("still.png"));
    EXPECT_THROW(sink->finish(), RenderFailure);
  }
  EXPECT_TRUE(listing().empty());
  std::fclose(std::fopen(path("blocker").c_str(), "w"));
  EXPECT_THROW(make_png_still_sink(path("blocker/still.png")), BadInput);
  EXPECT_EQ(listing(), std::set<std::string>{"blocker"});
}

TEST_F(FrameSinkTest, PngFramesFolder) {
  const int n = 5;
  {
    auto sink = make_png_frames_sink(path("frames/run"));
    for (int t = 0; t < n; ++t) sink->consume(synthetic_frame(40, 30, t));
    sink->finish();
  }
  std::set<std::string> expected;
  for (int t = 0; t < n; ++t) expected.insert("frame-0000" + std::to_string(t) + ".png");
  EXPECT_EQ(listing("frames/run"), expected);
  int w = 0, h = 0;
  EXPECT_EQ(png_pixel(path("frames/run/frame-00004.png"), 0, 0, w, h).size(), 4u);
  EXPECT_EQ(w, 40);
  EXPECT_EQ(h, 30);
}

TEST_F(FrameSinkTest, PngFramesDestroyedBeforeFinishLeaveNothing) {
  {
    auto sink = make_png_frames_sink(path("frames"));
    for (int t = 0; t < 3; ++t) sink->consume(synthetic_frame(40, 30, t));
    EXPECT_EQ(listing("frames").size(), 3u) << "frames appear as written";
  }
  EXPECT_TRUE(listing().empty());
  std::fclose(std::fopen(path("blocker").c_str(), "w"));
  EXPECT_THROW(make_png_frames_sink(path("blocker/frames")), BadInput);
}

TEST_F(FrameSinkTest, RawIsRgbaWithoutPadding) {
  const int n = 3, w = 37, h = 5;
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    auto sink = make_raw_sink(file);
    for (int t = 0; t < n; ++t) sink->consume(synthetic_frame(w, h, t, 20));
    sink->finish();
  }
  const std::vector<std::uint8_t> bytes = read_all(file);
  std::fclose(file);
  ASSERT_EQ(bytes.size(), static_cast<std::size_t>(n) * w * h * 4);
  std::size_t i = 0;
  for (int t = 0; t < n; ++t) {
    const Image frame = synthetic_frame(w, h, t);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x, i += 4) {
        const std::uint8_t* p = frame.row(y) + 4 * x;
        ASSERT_EQ(bytes[i + 0], p[2]) << t << " " << x << "," << y;
        ASSERT_EQ(bytes[i + 1], p[1]);
        ASSERT_EQ(bytes[i + 2], p[0]);
        ASSERT_EQ(bytes[i + 3], 255);
      }
    }
  }
}

TEST_F(FrameSinkTest, RawOnAClosedPipeIsRenderFailure) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  std::FILE* file = ::fdopen(fds[1], "w");
  ASSERT_NE(file, nullptr);
  {
    auto sink = make_raw_sink(file);
    try {
      sink->consume(synthetic_frame(64, 64, 0));
      ADD_FAILURE() << "no RenderFailure";
    } catch (const RenderFailure& e) {
      EXPECT_NE(std::string(e.what()).find("Broken pipe"), std::string::npos) << e.what();
    }
  }
  std::fclose(file);
}

TEST_F(FrameSinkTest, ThreadedWritesTheSameBytes) {
  const int n = 20, w = 48, h = 20;
  std::FILE* direct = std::tmpfile();
  std::FILE* threaded = std::tmpfile();
  ASSERT_TRUE(direct && threaded);
  {
    auto plain = make_raw_sink(direct);
    auto behind = make_threaded_sink(make_raw_sink(threaded), 3);
    for (int t = 0; t < n; ++t) {
      const Image frame = synthetic_frame(w, h, t, t % 2 * 8);
      plain->consume(frame);
      behind->consume(frame);
    }
    plain->finish();
    behind->finish();
  }
  const std::vector<std::uint8_t> a = read_all(direct);
  const std::vector<std::uint8_t> b = read_all(threaded);
  std::fclose(direct);
  std::fclose(threaded);
  EXPECT_EQ(a.size(), static_cast<std::size_t>(n) * w * h * 4);
  EXPECT_TRUE(a == b);
}

// Counts what the threaded sink does to it; slow, so that the queue fills.
class ProbeSink final : public FrameSink {
 public:
  struct Log {
    std::atomic<int> consumed{0};
    std::atomic<bool> finished{false};
    std::atomic<bool> destroyed{false};
  };
  ProbeSink(Log& log, int fail_at, int milliseconds = 5)
      : log_(log), fail_at_(fail_at), delay_(milliseconds) {}
  ~ProbeSink() override { log_.destroyed = true; }
  void consume(const Image&) override {
    std::this_thread::sleep_for(delay_);
    if (++log_.consumed == fail_at_) throw RenderFailure("probe: failed on frame 3");
  }
  void finish() override { log_.finished = true; }

 private:
  Log& log_;
  int fail_at_;
  std::chrono::milliseconds delay_;
};

// Runs `body` with a deadline, so that a deadlock fails the test instead of
// hanging the suite.
void within_seconds(int seconds, const std::function<void()>& body) {
  auto done = std::async(std::launch::async, body);
  if (done.wait_for(std::chrono::seconds(seconds)) != std::future_status::ready) {
    std::fprintf(stderr, "deadlock: the threaded sink did not return in %d s\n", seconds);
    std::abort();
  }
  done.get();
}

TEST_F(FrameSinkTest, ThreadedRethrowsTheInnerErrorWithoutDeadlock) {
  for (int depth : {1, 2, 4}) {
    within_seconds(10, [depth] {
      ProbeSink::Log log;
      auto sink = make_threaded_sink(std::make_unique<ProbeSink>(log, 3), depth);
      const Image frame = synthetic_frame(32, 32, 0);
      std::string message;
      try {
        for (int t = 0; t < 50; ++t) sink->consume(frame);
        sink->finish();
      } catch (const RenderFailure& e) {
        message = e.what();
      }
      EXPECT_EQ(message, "probe: failed on frame 3") << "depth " << depth;
      EXPECT_EQ(log.consumed, 3) << "the worker stops at the error";
      EXPECT_FALSE(log.finished);
      EXPECT_THROW(sink->finish(), RenderFailure) << "the error stays";
      sink.reset();
      EXPECT_TRUE(log.destroyed);
    });
  }
}

TEST_F(FrameSinkTest, ThreadedFinishDrainsThenFinishesInner) {
  within_seconds(10, [] {
    ProbeSink::Log log;
    auto sink = make_threaded_sink(std::make_unique<ProbeSink>(log, -1), 4);
    const Image frame = synthetic_frame(32, 32, 0);
    for (int t = 0; t < 12; ++t) sink->consume(frame);
    sink->finish();
    EXPECT_EQ(log.consumed, 12);
    EXPECT_TRUE(log.finished);
  });
}

TEST_F(FrameSinkTest, ThreadedDestroyedBeforeFinishStopsAndLeavesNothing) {
  within_seconds(10, [] {
    ProbeSink::Log log;
    {
      // Slow enough that the queue is still full when the sink goes.
      auto sink = make_threaded_sink(std::make_unique<ProbeSink>(log, -1, 50), 4);
      const Image frame = synthetic_frame(32, 32, 0);
      for (int t = 0; t < 8; ++t) sink->consume(frame);
    }
    EXPECT_TRUE(log.destroyed);
    EXPECT_FALSE(log.finished);
    EXPECT_LT(log.consumed, 8) << "queued frames are dropped, not encoded";
  });
  {
    auto sink = make_threaded_sink(make_mp4_sink(path("out.mp4"), settings(320, 240, 30)));
    for (int t = 0; t < 6; ++t) sink->consume(synthetic_frame(320, 240, t));
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(FrameSinkTest, ThreadedMp4) {
  const int n = 24;
  {
    auto sink = make_threaded_sink(make_mp4_sink(path("out.mp4"), settings(320, 240, 24)), 2);
    for (int t = 0; t < n; ++t) sink->consume(synthetic_frame(320, 240, t));
    sink->finish();
  }
  const VideoInfo info = probe_video(path("out.mp4"));
  EXPECT_EQ(info.frames, n);
  EXPECT_NEAR(info.duration, 1.0, 1e-3);
  EXPECT_EQ(listing(), std::set<std::string>{"out.mp4"});
}

}  // namespace
}  // namespace micro3d::render
