// Issue 15's rendering goals, measured in one run: for each clip,
//   render only   the GL scene, overlay and HUD into memory, every frame of
//                 the video (clip and held end), nothing encoded;
//   encode only   ffmpeg's libx264 (the same preset and crf, BT.709 as the
//                 MP4 sink) encoding those very frames from a raw file in the
//                 page cache: what the encoder alone needs;
//   end to end    what `micro3d-render video` does: rendering on this thread,
//                 encoding (make_video_sink, .mp4) on the sink's thread;
// at presets medium and veryfast, on the two clips of the issue: the kiting
// controller against the baseline on vulture-cloud, seed 2 (2296 frames at
// the default 4x), and the baseline against itself on clump-vs-clump, seed 4,
// at 1x (802 frames). Frame size and style are configs/render.yaml's.
//
// The machine is shared, so the ratios only mean something within one run:
// run with repetitions, interleaved, and compare medians:
//   build/benchmarks/render_speed_benchmark --benchmark_repetitions=3
//       --benchmark_enable_random_interleaving=true   (one command line)
// ffmpeg must be on PATH (the encode-only cases fail without it). The bare
// llvmpipe floor (../shared/bench/llvmpipe-floor.c) is a separate program:
// docs/PERFORMANCE.md runs it beside this.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "benchmarks/render_reference.hpp"
#include "loaders/sim_config.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "render/compositor.hpp"
#include "render/frame_sink.hpp"
#include "render/gl_context.hpp"
#include "render/heap_tuning.hpp"
#include "render/image.hpp"
#include "render/style.hpp"

namespace {

using namespace micro3d;
using namespace micro3d::render;

std::string scratch(const std::string& name) {
  return bench::scratch_path("render_speed", name);
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A clip: its replay, the style it plays with, and its frames on disk (raw
// BGRA, for ffmpeg) once the encode-only case first needs them.
struct Clip {
  RenderStyle style;
  std::string replay_path, raw_path;
  std::unique_ptr<render::Clip> clip;
  double camera_seconds = 0;  // load_clip: reading the replay and the whole clip's cameras
};

std::unique_ptr<GlContext>& gl() {
  static std::unique_ptr<GlContext> context = create_gl_context("osmesa");
  return context;
}

// Clips 0 and 1 play with the shipped style (the director camera, its
// inset and the event timeline); 2 and 3 are the same replays as the
// renderer drew them before issue 25 (the auto camera, no inset, no
// timeline), for the director's cost in the same run.
Clip& clip(int which) {
  static std::map<int, Clip> clips;
  auto it = clips.find(which);
  if (it != clips.end()) return it->second;
  Clip& c = clips[which];
  const SimConfig config = load_sim_config(MICRO3D_CONFIG_DIR);
  const bool before = which >= 2;
  const bool kiting = which % 2 == 0;
  const SkirmishSetup setup =
      kiting ? setup_from_config(config, "vulture-cloud", 2, 0,
                                 {params_source(config.dir + "/controllers/kiting.yaml"),
                                  baseline_source(config)})
             : setup_from_config(config, "clump-vs-clump", 4, 0,
                                 {baseline_source(config), baseline_source(config)});
  const PreparedSkirmish p = prepare(setup, "bench");
  c.replay_path =
      scratch(std::string(kiting ? "kiting" : "clump") + (before ? "-before" : "") + ".m3r");
  {
    ReplayRecorder recorder(c.replay_path, metadata_of(setup));
    run_skirmish(p.model, p.scenario, p.seed, &recorder);
  }
  c.style = load_style(MICRO3D_CONFIG_DIR "/render.yaml");
  if (!kiting) c.style.speed = 1;
  if (before) {
    c.style.camera.mode = CameraMode::kAuto;
    c.style.inset = InsetMode::kNone;
    c.style.timeline = false;
  }
  const double t0 = now();
  c.clip = load_clip(c.replay_path, c.style);
  c.camera_seconds = now() - t0;
  return c;
}

// Every frame of the video, as micro3d-render video plays them.
template <typename Each>
void play(Clip& c, Each each) {
  Compositor compositor(*gl(), c.style, *c.clip);
  const Viewport full{0, 0, c.style.width, c.style.height};
  Image image;
  for (int j = 0; j < c.clip->total(); ++j) {
    compositor.render({{c.clip.get(), j, full, Label::kHud}}, image);
    each(image);
  }
}

const char* kPresets[] = {"medium", "veryfast"};

void BM_RenderOnly(benchmark::State& state) {
  Clip& c = clip(static_cast<int>(state.range(0)));
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = now();
    play(c, [](const Image&) {});
    seconds = now() - t0;
    state.SetIterationTime(seconds);
  }
  state.counters["frames"] = c.clip->total();
  state.counters["fps"] = c.clip->total() / seconds;
  state.counters["load_s"] = c.camera_seconds;
}

void BM_EncodeOnly(benchmark::State& state) {
  Clip& c = clip(static_cast<int>(state.range(0)));
  const std::string preset = kPresets[state.range(1)];
  if (c.raw_path.empty()) {  // the frames, rendered before any clock starts
    c.raw_path = scratch(state.range(0) == 0 ? "kiting.bgra" : "clump.bgra");
    std::FILE* raw = std::fopen(c.raw_path.c_str(), "wb");
    play(c, [&](const Image& image) {
      std::fwrite(image.pixels.data(), 1, image.pixels.size(), raw);
    });
    std::fclose(raw);
  }
  const std::string out = scratch("ffmpeg.mp4");
  const std::string command = bench::x264_reference_command(
      c.raw_path, c.style.width, c.style.height, c.style.fps, preset, c.style.crf, out);
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = now();
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("ffmpeg failed (is it installed?)");
      return;
    }
    seconds = now() - t0;
    state.SetIterationTime(seconds);
  }
  state.counters["fps"] = c.clip->total() / seconds;
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(out));
  std::filesystem::remove(out);
}

void BM_EndToEnd(benchmark::State& state) {
  Clip& c = clip(static_cast<int>(state.range(0)));
  const std::string preset = kPresets[state.range(1)];
  const std::string out = scratch("video.mp4");
  double seconds = 0;
  for (auto _ : state) {
    const double t0 = now();
    auto sink = make_threaded_sink(
        make_video_sink(out, {c.style.width, c.style.height, c.style.fps, c.style.crf, preset}));
    play(c, [&](const Image& image) { sink->consume(image); });
    sink->finish();
    seconds = now() - t0;
    state.SetIterationTime(seconds);
  }
  state.counters["fps"] = c.clip->total() / seconds;
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(out));
  std::filesystem::remove(out);
}

// Clip 0: kiting on vulture-cloud (2296 frames); clip 1: clump-vs-clump (802);
// 2 and 3 the same as drawn before issue 25 (render only).
BENCHMARK(BM_RenderOnly)
    ->ArgName("clip")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_EncodeOnly)
    ->ArgNames({"clip", "veryfast"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_EndToEnd)
    ->ArgNames({"clip", "veryfast"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  tune_heap_for_frames();  // as micro3d-render does
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  // The frames on disk (several gigabytes) and the replays.
  for (const char* name : {"kiting.bgra", "clump.bgra", "kiting.m3r", "clump.m3r",
                           "kiting-before.m3r", "clump-before.m3r"})
    std::filesystem::remove(scratch(name));
  return 0;
}
