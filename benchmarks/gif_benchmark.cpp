// GIF through libavfilter's palettegen and paletteuse (render/gif_sink.cpp),
// issue 18, with each of paletteuse's dithers, on the same frames of real
// skirmishes at the GIF defaults (480x270, 15 fps, the shipped style;
// kiting.yaml against the baseline, seed 2, 900 ticks: clump-vs-clump and
// zealot-cloud with the director, clump-vs-clump with the fixed iso camera,
// where most pixels stay as they were from frame to frame). Each benchmark
// writes the clip's GIF with the sink alone (no encoding thread: the time is
// the sink's own), then decodes the file with libavformat and reports its
// size (`bytes`) and PSNR over every frame's RGB against the frames that
// went in (`psnr_db`). Commit 6619cd8 ran the same beside micro3d's former
// hand-written median cut (docs/PERFORMANCE.md, "GIF").
// Run: build/benchmarks/gif_benchmark
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include "benchmarks/render_reference.hpp"
#include "loaders/sim_config.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "render/compositor.hpp"
#include "render/frame_sink.hpp"
#include "render/gl_context.hpp"
#include "render/style.hpp"
#include "render/video_format.hpp"

namespace {

using namespace micro3d;
using namespace micro3d::render;

struct Clip {
  RenderStyle style;
  std::vector<Image> frames;
};

// The clip of `scenario` as micro3d-render video -o X.gif [--camera iso] draws it.
Clip make_clip_frames(const std::string& scenario, CameraMode camera) {
  static std::unique_ptr<GlContext> gl = create_gl_context("osmesa");
  const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR);
  const SkirmishSetup setup = setup_from_config(
      c, scenario, 2, 900, {params_source(c.dir + "/controllers/kiting.yaml"), baseline_source(c)});
  const PreparedSkirmish p = prepare(setup, "bench");
  const std::string path = bench::scratch_path("gif_bench", scenario + ".m3r");
  {
    ReplayRecorder recorder(path, metadata_of(setup));
    run_skirmish(p.model, p.scenario, p.seed, &recorder);
  }
  Clip out;
  out.style = load_style(MICRO3D_CONFIG_DIR "/render.yaml");
  out.style.height = height_for_width(kAnimationDefaultWidth, out.style.width, out.style.height);
  out.style.width = kAnimationDefaultWidth;
  out.style.fps = kAnimationDefaultFps;
  out.style.camera.mode = camera;
  const auto clip = load_clip(path, out.style);
  Compositor compositor(*gl, out.style, *clip);
  const Viewport full{0, 0, out.style.width, out.style.height};
  for (int j = 0; j < clip->total(); ++j) {
    out.frames.emplace_back();
    compositor.render({{clip.get(), j, full, Label::kHud}}, out.frames.back());
  }
  std::filesystem::remove(path);
  return out;
}

// "clump-vs-clump" (the director, the default camera) or "clump-vs-clump-iso".
const Clip& clip_of(const std::string& name) {
  static std::map<std::string, Clip> clips;
  auto it = clips.find(name);
  if (it == clips.end()) {
    const bool iso = name.ends_with("-iso");
    it = clips
             .emplace(name, make_clip_frames(iso ? name.substr(0, name.size() - 4) : name,
                                             iso ? CameraMode::kIso : CameraMode::kDirector))
             .first;
  }
  return it->second;
}

// PSNR over R, G and B of every frame of the GIF at `path` against `frames`.
double gif_psnr(const std::string& path, const std::vector<Image>& frames) {
  AVFormatContext* in = nullptr;
  if (avformat_open_input(&in, path.c_str(), nullptr, nullptr) < 0) return 0;
  avformat_find_stream_info(in, nullptr);
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(in, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, in->streams[stream]->codecpar);
  avcodec_open2(dec, codec, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  std::vector<std::uint8_t> rgb;
  double squared = 0;
  std::size_t bytes = 0, index = 0;
  auto take = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      const int w = frame->width, h = frame->height;
      sws = sws_getCachedContext(sws, w, h, static_cast<AVPixelFormat>(frame->format), w, h,
                                 AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr, nullptr);
      rgb.resize(static_cast<std::size_t>(3) * w * h);
      std::uint8_t* dst[1] = {rgb.data()};
      const int stride[1] = {3 * w};
      sws_scale(sws, frame->data, frame->linesize, 0, h, dst, stride);
      if (index < frames.size()) {
        const Image& src = frames[index];
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
              const double d = rgb[3 * (y * w + x) + c] - src.row(y)[4 * x + 2 - c];
              squared += d * d;
            }
        bytes += static_cast<std::size_t>(3) * w * h;
      }
      ++index;
    }
  };
  while (av_read_frame(in, packet) >= 0) {
    if (packet->stream_index == stream) avcodec_send_packet(dec, packet);
    av_packet_unref(packet);
    take();
  }
  avcodec_send_packet(dec, nullptr);
  take();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&dec);
  avformat_close_input(&in);
  if (index != frames.size() || bytes == 0) return 0;  // a frame lost: no score
  const double mse = squared / bytes;
  return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99;
}

using MakeSink = std::function<std::unique_ptr<FrameSink>(const std::string&, VideoSettings)>;

void write_gif(benchmark::State& state, const std::string& scenario, const MakeSink& make) {
  const Clip& clip = clip_of(scenario);
  const VideoSettings settings{clip.style.width, clip.style.height, clip.style.fps, 20, "", ""};
  const std::string path = bench::scratch_path("gif_bench", scenario + ".gif");
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto sink = make(path, settings);
    for (const Image& frame : clip.frames) sink->consume(frame);
    sink->finish();
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["frames"] = static_cast<double>(clip.frames.size());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  state.counters["psnr_db"] = gif_psnr(path, clip.frames);
  std::filesystem::remove(path);
}

MakeSink dither(const std::string& name) {
  return [name](const std::string& path, VideoSettings s) {
    s.gif_dither = name;
    return make_gif_sink(path, s);
  };
}

void register_all() {
  for (const std::string scenario : {"clump-vs-clump", "zealot-cloud", "clump-vs-clump-iso"}) {
    const std::vector<std::pair<std::string, MakeSink>> methods = {
        {"none", dither("none")},  // the default (configs/render.yaml)
        {"bayer", dither("bayer")},
        {"floyd_steinberg", dither("floyd_steinberg")},
        {"sierra2_4a", dither("sierra2_4a")},  // paletteuse's own default
        {"none_again", dither("none")}};
    for (const auto& [name, make] : methods)
      benchmark::RegisterBenchmark(
          ("BM_Gif/" + scenario + "/" + name).c_str(),
          [scenario, make](benchmark::State& s) { write_gif(s, scenario, make); })
          ->Iterations(1)
          ->UseManualTime()
          ->Unit(benchmark::kSecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  av_log_set_level(AV_LOG_ERROR);  // palettegen reports its colours at INFO
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
