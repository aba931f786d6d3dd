#include "render/jobs.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "render/compositor.hpp"
#include "render/frame_sink.hpp"
#include "render/gl_context.hpp"
#include "render/progress.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;

// The sink the options ask for (exactly one of -o, --png-frames, --raw),
// behind the encoding thread.
std::unique_ptr<FrameSink> open_sink(const OutputOptions& o, const RenderStyle& style) {
  const int chosen = !o.out.empty() + !o.png_frames.empty() + !o.raw.empty();
  if (chosen != 1) throw BadInput("choose one output: -o FILE, --png-frames DIR or --raw -");
  if (o.frame_time >= 0 && o.out.empty()) throw BadInput("--frame needs -o STILL.png");
  std::unique_ptr<FrameSink> sink;
  if (!o.out.empty()) {
    if (o.frame_time >= 0) return make_png_still_sink(o.out);
    sink = make_mp4_sink(o.out, {style.width, style.height, style.fps, style.crf, style.preset});
  } else if (!o.png_frames.empty()) {
    sink = make_png_frames_sink(o.png_frames);
  } else {
    if (o.raw != "-") throw BadInput("--raw takes '-' (standard output)");
    sink = make_raw_sink(stdout);
  }
  return make_threaded_sink(std::move(sink));
}

std::unique_ptr<GlContext> open_gl(const OutputOptions& o) {
  auto gl = create_gl_context(o.gl);
  if (o.verbose)
    std::fprintf(stderr, "micro3d-render: %s: %s\n", gl->backend(), gl->renderer().c_str());
  return gl;
}

int still_frame(double game_time, const RenderStyle& style, int frames) {
  if (!std::isfinite(game_time)) throw BadInput("--frame: not a time");
  const int f = static_cast<int>(std::lround(game_time / style.speed * style.fps));
  return std::clamp(f, 0, frames - 1);
}

// Renders frames [0, count) of `tiles_at(j)` into the sink.
template <typename TilesAt>
void play(Compositor& compositor, FrameSink& sink, int count, const OutputOptions& o,
          const std::string& what, TilesAt tiles_at) {
  Image image;
  Progress progress(what, count, !o.quiet);
  for (int j = 0; j < count; ++j) {
    compositor.render(tiles_at(j), image);
    sink.consume(image);
    progress.update(j + 1);
  }
  sink.finish();
  progress.finish();
}

}  // namespace

namespace {

// One replay full frame with its HUD, or several in a grid with tile labels;
// all synchronised in game time and lasting as long as the longest.
void render_clips(const std::vector<std::string>& paths, const RenderStyle& style,
                  const OutputOptions& o, const std::string& what) {
  std::vector<std::unique_ptr<Clip>> clips;
  int frames = 0;
  for (const auto& p : paths) {
    clips.push_back(load_clip(p, style));
    frames = std::max(frames, clips.back()->total());
  }
  auto sink = open_sink(o, style);
  auto gl = open_gl(o);
  Compositor compositor(*gl, style, *clips.front());
  const std::vector<Viewport> tiles =
      grid_viewports(static_cast<int>(clips.size()), style.width, style.height);
  const Label label = clips.size() == 1 ? Label::kHud : Label::kTile;
  auto at = [&](int j) {
    std::vector<Tile> t;
    for (std::size_t k = 0; k < clips.size(); ++k)
      t.push_back({clips[k].get(), j, tiles[k], label});
    return t;
  };
  if (o.frame_time >= 0) {
    const int f = still_frame(o.frame_time, style, frames);
    play(compositor, *sink, 1, o, "still", [&](int) { return at(f); });
    return;
  }
  play(compositor, *sink, frames, o, what, at);
}

}  // namespace

void run_video(const std::string& path, const RenderStyle& style, const OutputOptions& o) {
  render_clips({path}, style, o, "video");
}

void run_compare(const std::vector<std::string>& paths, const RenderStyle& style,
                 const OutputOptions& o) {
  if (paths.size() < 2 || paths.size() > 9) throw BadInput("compare takes 2 to 9 replays");
  render_clips(paths, style, o, "compare");
}

namespace {

struct ReelEntry {
  std::string file, role, scenario, label;
  std::uint64_t member = 0;
  double member_damage_done = 0, member_survival = 0, damage_done = 0, survival = 0;
};

std::string fixed3(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

}  // namespace

void run_reel(const std::string& index_arg, const RenderStyle& style, const OutputOptions& o) {
  if (o.frame_time >= 0) throw BadInput("--frame is for video and compare");
  fs::path index = index_arg;
  if (fs::is_directory(index)) index /= "index.json";
  YAML::Node root;
  try {
    root = YAML::LoadFile(index.string());
  } catch (const YAML::BadFile&) {
    throw BadInput(index.string() + ": cannot open file");
  } catch (const YAML::Exception& e) {
    throw BadInput(index.string() + ": not a replay index: " + e.msg);
  }
  std::vector<ReelEntry> entries;
  std::string experiment;
  try {
    experiment = root["experiment"] ? root["experiment"].as<std::string>() : "micro3d";
    const YAML::Node replays = root["replays"];
    if (!replays || !replays.IsSequence() || replays.size() == 0)
      throw BadInput(index.string() + ": lists no replays");
    for (const auto& r : replays) {
      ReelEntry e;
      e.file = r["file"].as<std::string>();
      e.role = r["role"].as<std::string>();
      e.scenario = r["scenario_label"] ? r["scenario_label"].as<std::string>()
                                       : r["scenario"].as<std::string>();
      e.label = r["label"].as<std::string>();
      e.member = r["member"].as<std::uint64_t>();
      e.member_damage_done = r["member_damage_done"].as<double>();
      e.member_survival = r["member_survival"].as<double>();
      e.damage_done = r["damage_done"].as<double>();
      e.survival = r["survival"].as<double>();
      entries.push_back(e);
    }
  } catch (const YAML::Exception& e) {
    throw BadInput(index.string() + ": not a replay index (" + e.msg + ")");
  }
  std::vector<std::unique_ptr<Clip>> clips;
  for (const auto& e : entries)
    clips.push_back(load_clip((index.parent_path() / e.file).string(), style));
  auto sink = open_sink(o, style);
  auto gl = open_gl(o);
  Compositor compositor(*gl, style, *clips.front());

  const int title_frames = static_cast<int>(std::lround(2.5 * style.fps));
  const int caption_frames = 2 * style.fps;
  int total = 2 * title_frames;
  for (const auto& c : clips) total += caption_frames + c->total();
  Image image;
  Progress progress("reel", total, !o.quiet);
  int done = 0;
  auto emit = [&] {
    sink->consume(image);
    progress.update(++done);
  };
  compositor.card(
      experiment,
      {"Pareto-front members evolved by NSGA-II", std::to_string(entries.size()) + " skirmishes",
       "damage done and survival, against the baseline AI"},
      image);
  for (int k = 0; k < title_frames; ++k) emit();
  const Viewport full{0, 0, style.width, style.height};
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const ReelEntry& e = entries[c];
    compositor.card(
        "member " + std::to_string(e.member) + " (" + e.role + ")",
        {"front: damage done " + fixed3(e.member_damage_done) + ", survival " +
             fixed3(e.member_survival),
         e.scenario + ": damage done " + fixed3(e.damage_done) + ", survival " + fixed3(e.survival),
         "behaviour: " + e.label},
        image);
    for (int k = 0; k < caption_frames; ++k) emit();
    for (int j = 0; j < clips[c]->total(); ++j) {
      compositor.render({{clips[c].get(), j, full, Label::kHud}}, image);
      emit();
    }
  }
  compositor.card("micro3d",
                  {"after Louis and Liu, \"Multi-objective evolution for 3D RTS Micro\"",
                   "rendered off-screen with OSMesa, encoded with libx264"},
                  image);
  for (int k = 0; k < title_frames; ++k) emit();
  sink->finish();
  progress.finish();
}

}  // namespace micro3d::render
