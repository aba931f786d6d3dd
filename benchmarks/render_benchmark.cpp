// The renderer's throughput on a 60-second clip at 1280x720, 30 fps (1801
// frames) of a real skirmish (the kiting controller against the baseline on
// vulture-cloud, seed 2), in three runs of the same frames:
//   render only     GL scene, overlay and HUD into memory;
//   encode only     ffmpeg (libx264, the same preset and crf) encoding those
//                   frames from a pipe: the time the encoder alone needs;
//   render+encode   what micro3d-render video does: rendering on this
//                   thread, encoding on the sink's thread.
// And the 2D layer alone, per call (draw_hud, with and without the outcome
// banner, draw_tile_label, draw_card), on a frame of the renderer's own
// layout: what the HUD costs every video frame.
// Run: build/benchmarks/render_benchmark (needs ffmpeg on PATH for the
// second; it is skipped otherwise); --benchmark_filter=Draw for the 2D layer.
#include <benchmark/benchmark.h>
#include <cairo.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "benchmarks/render_reference.hpp"
#include "loaders/sim_config.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "render/compositor.hpp"
#include "render/frame_sink.hpp"
#include "render/gl_context.hpp"
#include "render/hud.hpp"
#include "render/image.hpp"
#include "render/style.hpp"

namespace {

using namespace micro3d;
using namespace micro3d::render;

constexpr double kClipSeconds = 60;

std::string scratch(const std::string& name) {
  return bench::scratch_path("render_bench", name);
}

struct Fixture {
  RenderStyle style;
  std::string replay_path;
  std::unique_ptr<GlContext> gl;
  std::unique_ptr<Clip> clip;
  std::vector<Image> frames;  // every frame in memory, for ffmpeg
};

Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR);
    const SkirmishSetup setup =
        setup_from_config(c, "vulture-cloud", 2, 0,
                          {params_source(c.dir + "/controllers/kiting.yaml"), baseline_source(c)});
    const PreparedSkirmish p = prepare(setup, "bench");
    x.replay_path = scratch(".m3r");
    ReplayRecorder recorder(x.replay_path, metadata_of(setup));
    run_skirmish(p.model, p.scenario, p.seed, &recorder);
    x.style = load_style(MICRO3D_CONFIG_DIR "/render.yaml");
    // Game time stretched or squeezed so that the video lasts 60 s.
    auto probe = load_clip(x.replay_path, x.style);
    x.style.speed = probe->playback->duration() / kClipSeconds;
    x.clip = load_clip(x.replay_path, x.style);
    x.gl = create_gl_context("osmesa");
    return x;
  }();
  return f;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void BM_RenderOnly(benchmark::State& state) {
  Fixture& f = fixture();
  Compositor compositor(*f.gl, f.style, *f.clip);
  const Viewport full{0, 0, f.style.width, f.style.height};
  double seconds = 0;
  Image image;
  for (auto _ : state) {
    const double t0 = now();
    for (int j = 0; j < f.clip->frames; ++j)
      compositor.render({{f.clip.get(), j, full, Label::kHud}}, image);
    seconds = now() - t0;
    state.SetIterationTime(seconds);
  }
  state.counters["frames"] = f.clip->frames;
  state.counters["fps"] = f.clip->frames / seconds;
}
BENCHMARK(BM_RenderOnly)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

void BM_EncodeOnlyFfmpeg(benchmark::State& state) {
  Fixture& f = fixture();
  {
    // The frames, rendered before the clock starts (6.6 GB at 720p).
    Compositor compositor(*f.gl, f.style, *f.clip);
    const Viewport full{0, 0, f.style.width, f.style.height};
    f.frames.assign(f.clip->frames, Image());
    for (int j = 0; j < f.clip->frames; ++j)
      compositor.render({{f.clip.get(), j, full, Label::kHud}}, f.frames[j]);
  }
  const std::string out = scratch("_ffmpeg.mp4");
  const std::string command = bench::x264_reference_command(
      "-", f.style.width, f.style.height, f.style.fps, f.style.preset, f.style.crf, out);
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = now();
    FILE* pipe = ::popen(command.c_str(), "w");
    if (!pipe) {
      state.SkipWithError("cannot run ffmpeg");
      return;
    }
    for (const Image& image : f.frames)
      std::fwrite(image.pixels.data(), 1, image.pixels.size(), pipe);
    if (::pclose(pipe) != 0) {
      state.SkipWithError("ffmpeg failed (is it installed?)");
      return;
    }
    seconds = now() - t0;
    state.SetIterationTime(seconds);
  }
  std::filesystem::remove(out);
  state.counters["fps"] = f.frames.size() / seconds;
}
BENCHMARK(BM_EncodeOnlyFfmpeg)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

void BM_RenderAndEncode(benchmark::State& state) {
  Fixture& f = fixture();
  f.frames.clear();
  f.frames.shrink_to_fit();
  Compositor compositor(*f.gl, f.style, *f.clip);
  const Viewport full{0, 0, f.style.width, f.style.height};
  const std::string out = scratch("_video.mp4");
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = now();
    auto sink = make_threaded_sink(make_mp4_sink(
        out, {f.style.width, f.style.height, f.style.fps, f.style.crf, f.style.preset}));
    Image image;
    for (int j = 0; j < f.clip->frames; ++j) {
      compositor.render({{f.clip.get(), j, full, Label::kHud}}, image);
      sink->consume(image);
    }
    sink->finish();
    seconds = now() - t0;
    state.SetIterationTime(seconds);
  }
  std::filesystem::remove(out);
  state.counters["fps"] = f.clip->frames / seconds;
}
BENCHMARK(BM_RenderAndEncode)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

HudState sample_hud_state() {
  HudState s;
  s.game_time = 12.3;
  s.game_length = 60;
  s.side_names = {"vultures", "zealots"};
  s.alive = {3, 2};
  s.units = {3, 5};
  s.damage_done = 0.42;
  s.survival = 0.8;
  s.member = "member 69 (knee)  damage done 0.035  survival 0.556";
  s.behaviour = "kiting";
  s.scenario = "vulture-cloud, seed 42";
  return s;
}

// Calls `draw(cr, width, height)` on a frame as the compositor wraps it:
// cairo ARGB32 over an Image's own pixels.
template <typename Draw>
void draw_2d(benchmark::State& state, Draw draw) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Image image(w, h);
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      image.pixels.data(), CAIRO_FORMAT_ARGB32, w, h, image.stride);
  cairo_t* cr = cairo_create(surface);
  draw(cr, w, h);  // warms the font caches, as after a video's first frame
  for (auto _ : state) draw(cr, w, h);
  cairo_surface_flush(surface);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}

void BM_DrawHud(benchmark::State& state) {
  const HudState s = sample_hud_state();
  draw_2d(state, [&](cairo_t* cr, int w, int h) { draw_hud(cr, w, h, s, HudStyle{}); });
}
BENCHMARK(BM_DrawHud)->Args({1280, 720})->Args({1920, 1080})->Unit(benchmark::kMicrosecond);

void BM_DrawHudWithBanner(benchmark::State& state) {
  HudState s = sample_hud_state();
  s.outcome = "zealots win";
  draw_2d(state, [&](cairo_t* cr, int w, int h) { draw_hud(cr, w, h, s, HudStyle{}); });
}
BENCHMARK(BM_DrawHudWithBanner)->Args({1920, 1080})->Unit(benchmark::kMicrosecond);

void BM_DrawTileLabel(benchmark::State& state) {
  const HudState s = sample_hud_state();
  draw_2d(state, [&](cairo_t* cr, int w, int h) { draw_tile_label(cr, w, h, s, HudStyle{}); });
}
BENCHMARK(BM_DrawTileLabel)->Args({640, 360})->Unit(benchmark::kMicrosecond);

void BM_DrawCard(benchmark::State& state) {
  const std::vector<std::string> lines{"vulture-cloud, seed 42", "member 69"};
  draw_2d(state, [&](cairo_t* cr, int w, int h) {
    draw_card(cr, w, h, "Vultures vs zealots", lines, HudStyle{});
  });
}
BENCHMARK(BM_DrawCard)->Args({1920, 1080})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
