#include "render/jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include <unistd.h>

#include "render/camera_log.hpp"
#include "render/compositor.hpp"
#include "render/frame_sink.hpp"
#include "render/gl_context.hpp"
#include "render/progress.hpp"
#include "render/render_error.hpp"
#include "render/video_format.hpp"
#include "replays/behaviour.hpp"
#include "replays/member_replay.hpp"
#include "replays/replay_error.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"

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
    sink = make_video_sink(o.out, {style.width, style.height, style.fps, style.crf, style.preset,
                                   style.gif_dither, style.encoder_threads});
  } else if (!o.png_frames.empty()) {
    sink = make_png_frames_sink(o.png_frames);
  } else {
    if (o.raw != "-") throw BadInput("--raw takes '-' (standard output)");
    sink = make_raw_sink(stdout);
  }
  return make_threaded_sink(std::move(sink));
}

// --camera-log and no other output: the log alone, nothing rendered.
bool log_only(const OutputOptions& o) {
  return !o.camera_log.empty() && o.out.empty() && o.png_frames.empty() && o.raw.empty() &&
         o.frame_time < 0;
}

std::unique_ptr<GlContext> open_gl(const OutputOptions& o) {
  auto gl = create_gl_context(o.gl);
  if (o.verbose)
    std::fprintf(stderr, "micro3d-render: %s: %s\n", gl->backend(), gl->renderer().c_str());
  return gl;
}

// The frame showing game time T: the nearest, so a still is the video's
// frame at T (with slow motion too).
int still_frame(double game_time, const RenderStyle& style, int frames) {
  if (!std::isfinite(game_time)) throw BadInput("--frame: not a time");
  if (style.slowmo <= 1) {
    const int f = static_cast<int>(std::lround(game_time / style.speed * style.fps));
    return std::clamp(f, 0, frames - 1);
  }
  return -1;  // the clip's own times decide (nearest_frame)
}

int nearest_frame(const Clip& clip, double game_time) {
  const auto it = std::lower_bound(clip.times.begin(), clip.times.end(), game_time);
  if (it == clip.times.end()) return clip.frames - 1;
  const int k = static_cast<int>(it - clip.times.begin());
  return k > 0 && game_time - clip.times[k - 1] < *it - game_time ? k - 1 : k;
}

// Logs the cameras of output frame j's tiles (tile k is clip k).
void log_tiles(CameraLog& log, const std::vector<Tile>& tiles, int j, const RenderStyle& style) {
  for (std::size_t k = 0; k < tiles.size(); ++k)
    log.add(static_cast<int>(k), j, *tiles[k].clip, tiles[k].frame, tiles[k].viewport, style);
}

// Renders frames [0, count) of `tiles_at(j)` into the sink, and logs each
// tile's cameras.
template <typename TilesAt>
void play(Compositor& compositor, FrameSink& sink, CameraLog& log, const RenderStyle& style,
          int count, const OutputOptions& o, const std::string& what, TilesAt tiles_at) {
  Image image;
  Progress progress(what, count, !o.quiet);
  for (int j = 0; j < count; ++j) {
    const std::vector<Tile> tiles = tiles_at(j);
    compositor.render(tiles, image);
    log_tiles(log, tiles, j, style);
    sink.consume(image);
    progress.update(j + 1);
  }
  sink.finish();
  log.finish();
  progress.finish();
}

}  // namespace

namespace {

// A card: its title and lines.
struct Card {
  std::string title;
  std::vector<std::string> lines;
};

// A comparison's title and legend for its grid's spare cells: the common
// scenario, how the tiles run, and each side's name and units (the card's
// colour bars under the title are the sides' colours).
Card comparison_legend(const std::vector<const replay::Metadata*>& metas) {
  bool one_scenario = true;
  std::array<bool, 2> one_units{true, true}, one_side{true, true};
  const replay::Metadata& first = *metas.front();
  for (const replay::Metadata* m : metas) {
    one_scenario = one_scenario && m->scenario == first.scenario;
    for (int s = 0; s < 2; ++s) {
      one_units[s] = one_units[s] && replay::side_units(*m, s) == replay::side_units(first, s);
      one_side[s] =
          one_side[s] && replay::side_description(*m, s) == replay::side_description(first, s);
    }
  }
  Card card{one_scenario ? first.scenario : "Comparison", {}};
  card.lines.push_back(std::to_string(metas.size()) +
                       " skirmishes side by side, synchronised in game time");
  for (int s = 0; s < 2; ++s) {
    const std::string bar = s == 0 ? "left bar: " : "right bar: ";
    if (one_side[s])
      card.lines.push_back(bar + replay::side_description(first, s));
    else if (one_units[s])
      card.lines.push_back(bar + replay::side_units(first, s) + ", a different " +
                           first.sides[s].name + " in each tile");
  }
  card.lines.push_back("each tile names its member and outcome");
  return card;
}

// One clip full frame with its HUD, or several in a grid (`tiles`) with
// tile labels; all synchronised in game time and lasting as long as the
// longest.
void play_clips(const std::vector<std::unique_ptr<Clip>>& clips, const std::vector<Viewport>& tiles,
                const RenderStyle& style, const OutputOptions& o, const std::string& what) {
  int frames = 0;
  for (const auto& clip : clips) frames = std::max(frames, clip->total());
  const Label label = clips.size() == 1 ? Label::kHud : Label::kTile;
  auto at = [&](int j) {
    std::vector<Tile> t;
    for (std::size_t k = 0; k < clips.size(); ++k)
      t.push_back({clips[k].get(), j, tiles[k], label});
    return t;
  };
  if (log_only(o)) {
    // The cameras are decided before the first frame and the log needs no
    // pixels: write it without OpenGL (an audit of a clip's shots in
    // seconds, not the minutes of rendering it).
    CameraLog log(o.camera_log);
    Progress progress("camera log", frames, !o.quiet);
    for (int j = 0; j < frames; ++j) {
      log_tiles(log, at(j), j, style);
      progress.update(j + 1);
    }
    log.finish();
    progress.finish();
    return;
  }
  auto sink = open_sink(o, style);
  CameraLog log(o.camera_log);
  auto gl = open_gl(o);
  Compositor compositor(*gl, style, *clips.front());
  if (clips.size() > 1 && style.show_hud) {
    std::vector<const replay::Metadata*> metas;
    for (const auto& clip : clips) metas.push_back(&clip->replay.meta);
    const Card legend = comparison_legend(metas);
    compositor.set_spare_card(
        spare_viewports(static_cast<int>(clips.size()), style.width, style.height), legend.title,
        legend.lines);
  }
  if (o.frame_time >= 0) {
    int f = still_frame(o.frame_time, style, frames);
    if (f < 0) f = nearest_frame(*clips.front(), o.frame_time);
    play(compositor, *sink, log, style, 1, o, "still", [&](int) { return at(f); });
    return;
  }
  play(compositor, *sink, log, style, frames, o, what, at);
}

// Replays from files, each framed for its tile of the grid.
void render_clips(const std::vector<std::string>& paths, const RenderStyle& job_style,
                  const OutputOptions& o, const std::string& what) {
  // Tiles side by side already: a split screen in each would read as more tiles.
  RenderStyle style = job_style;
  if (paths.size() > 1) style.camera.director.max_views = 1;
  const std::vector<Viewport> tiles =
      grid_viewports(static_cast<int>(paths.size()), style.width, style.height);
  std::vector<std::unique_ptr<Clip>> clips;
  for (std::size_t k = 0; k < paths.size(); ++k)
    clips.push_back(load_clip(paths[k], style, double(tiles[k].width) / tiles[k].height,
                              paths.size() > 1 ? tiles[k].height : 0));
  play_clips(clips, tiles, style, o, what);
}

replay::Replay read_replay(const std::string& path) {
  try {
    return replay::load_replay(path);
  } catch (const replay::ReplayError& e) {
    throw BadInput(e.what());
  }
}

}  // namespace

void run_video(const std::string& path, const RenderStyle& style, const OutputOptions& o) {
  render_clips({path}, style, o, "video");
}

void run_compare(const std::vector<std::string>& paths, const RenderStyle& style,
                 const OutputOptions& o) {
  if (paths.size() < 2 || paths.size() > 9) throw BadInput("compare takes 2 to 9 replays");
  if (style.slowmo > 1)
    throw BadInput(
        "--slowmo: a comparison keeps its tiles in step in game time; slow motion is "
        "for video and reel");
  render_clips(paths, style, o, "compare");
}

void run_overlay(const std::string& first, const std::string& second, const RenderStyle& style,
                 const OutputOptions& o) {
  GhostOverlay overlay = ghost_overlay(read_replay(first), first, read_replay(second), second);
  std::vector<std::unique_ptr<Clip>> clips;
  clips.push_back(make_ghost_clip(std::move(overlay), style));
  clips.back()->path = first;
  play_clips(clips, {{0, 0, style.width, style.height}}, style, o, "overlay");
}

namespace {

std::string fixed3(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

// The reel of an index: its title card, and each replay's clip with the
// caption card before it.
struct Reel {
  Card title;
  std::vector<std::unique_ptr<Clip>> clips;
  std::vector<Card> captions;
};

// What a replay says of itself (its member, both sides by units and
// controller, this skirmish for the member's side) and the behaviour label
// replays/ gives that side.
Card caption_of(const Clip& clip, const replay::IndexedReplay& entry) {
  const replay::Metadata& meta = clip.replay.meta;
  const replay::MemberReplay m =
      replay::member_replay_of(meta, clip.replay.summary, entry.member_side);
  const replay::Behaviour b = replay::analyse_behaviour(clip.replay);
  const std::string behaviour = "behaviour: " + replay::behaviour_text(b, meta, entry.member_side);
  const std::string skirmish = entry.scenario_label + ": damage done " +
                               fixed3(m.result.damage_done) + ", survival " +
                               fixed3(m.result.survival);
  std::vector<std::string> lines;
  if (m.has_member)
    lines.push_back("front: damage done " + fixed3(m.member_damage_done) + ", survival " +
                    fixed3(m.member_survival));
  lines.push_back(replay::side_description(meta, 0) + "  against  " +
                  replay::side_description(meta, 1));
  lines.push_back(skirmish);
  lines.push_back(behaviour);
  if (!m.has_member) return {fs::path(entry.file).filename().string(), lines};
  return {member_title(meta.member), lines};
}

}  // namespace

std::vector<std::string> reel_title_lines(const replay::ReplayIndex& index,
                                          const std::vector<const replay::Metadata*>& metas) {
  bool members = true;
  std::vector<std::string> opponents;
  for (std::size_t k = 0; k < index.replays.size(); ++k) {
    const replay::Metadata& meta = *metas[k];
    members = members && meta.member.present;
    const int other = 1 - index.replays[k].member_side;
    const std::string who = replay::side_description(meta, other);
    if (std::find(opponents.begin(), opponents.end(), who) == opponents.end())
      opponents.push_back(who);
  }
  std::vector<std::string> lines = {
      members ? "Pareto-front members evolved by NSGA-II" : "Skirmish replays",
      std::to_string(index.replays.size()) + " skirmishes, damage done and survival"};
  if (opponents.size() <= 2) {
    for (std::size_t k = 0; k < opponents.size(); ++k)
      lines.push_back((k == 0 ? "against " : "and ") + opponents[k]);
  } else {
    lines.push_back("against " + std::to_string(opponents.size()) + " different opponents");
  }
  return lines;
}

namespace {

// The index (written by replays/replay_index, as `micro3d record` and the
// experiment write it) and its replays, each read and checked.
Reel read_reel(const std::string& index_arg, const RenderStyle& style) {
  const std::string path = replay::replay_index_path(index_arg);
  const replay::ReplayIndex index = replay::read_replay_index(path);
  if (index.replays.empty()) throw BadInput(path + ": lists no replays");
  Reel reel;
  for (const replay::IndexedReplay& entry : index.replays) {
    reel.clips.push_back(load_clip((fs::path(path).parent_path() / entry.file).string(), style));
    reel.captions.push_back(caption_of(*reel.clips.back(), entry));
  }
  std::vector<const replay::Metadata*> metas;
  for (const auto& clip : reel.clips) metas.push_back(&clip->replay.meta);
  reel.title = {index.title, reel_title_lines(index, metas)};
  return reel;
}

// The closing card's second line: the back-end that really drew the frames
// (OSMesa or EGL), and the encoding of the file being written (none for raw
// or PNG frames).
std::string made_with(const GlContext& gl, const OutputOptions& o) {
  const std::string backend = std::string(gl.backend()) == "egl" ? "EGL" : "OSMesa";
  std::string made = "rendered off-screen with " + backend;
  if (!o.out.empty() && o.frame_time < 0 && o.png_frames.empty() && o.raw.empty())
    made += ", encoded as " + encoding_of(video_format_of(o.out));
  return made;
}

const std::vector<std::string> kClosingTitle = {
    "after Louis and Liu, \"Multi-objective evolution for 3D RTS Micro\""};

// Title card, each caption and clip, closing card: 2.5 s for each of the
// two cards, 2 s for each caption.
int title_frames(const RenderStyle& style) {
  return static_cast<int>(std::lround(2.5 * style.fps));
}
int caption_frames(const RenderStyle& style) {
  return 2 * style.fps;
}

void play_reel(const Reel& reel, const RenderStyle& style, const OutputOptions& o) {
  auto sink = open_sink(o, style);
  CameraLog log(o.camera_log);
  auto gl = open_gl(o);
  Compositor compositor(*gl, style, *reel.clips.front());
  int total = 2 * title_frames(style);
  for (const auto& c : reel.clips) total += caption_frames(style) + c->total();
  Image image;
  Progress progress("reel", total, !o.quiet);
  int done = 0;
  auto emit = [&](int frames) {
    for (int k = 0; k < frames; ++k) {
      sink->consume(image);
      progress.update(++done);
    }
  };
  compositor.card(reel.title.title, reel.title.lines, image);
  emit(title_frames(style));
  const Viewport full{0, 0, style.width, style.height};
  for (std::size_t c = 0; c < reel.clips.size(); ++c) {
    compositor.card(reel.captions[c].title, reel.captions[c].lines, image);
    emit(caption_frames(style));
    for (int j = 0; j < reel.clips[c]->total(); ++j) {
      compositor.render({{reel.clips[c].get(), j, full, Label::kHud}}, image);
      log.add(static_cast<int>(c), done, *reel.clips[c], j, full, style);
      emit(1);
    }
  }
  std::vector<std::string> closing = kClosingTitle;
  closing.push_back(made_with(*gl, o));
  compositor.card("micro3d", closing, image);
  emit(title_frames(style));
  sink->finish();
  log.finish();
  progress.finish();
}

// The cards' videos while a reel is joined: beside the reel, named as
// AtomicFile names its temporaries, and removed however the join ends.
class CardFiles {
 public:
  explicit CardFiles(const std::string& out) : stem_(out + ".tmp." + std::to_string(::getpid())) {}
  ~CardFiles() {
    std::error_code ignored;
    for (const std::string& f : files_) fs::remove(f, ignored);
  }
  CardFiles(const CardFiles&) = delete;
  CardFiles& operator=(const CardFiles&) = delete;
  std::string add(const std::string& extension) {
    files_.push_back(stem_ + ".card-" + std::to_string(files_.size()) + extension);
    return files_.back();
  }

 private:
  std::string stem_;
  std::vector<std::string> files_;
};

// The same reel from its replays' clips, already rendered (`micro3d-render
// video` of each replay, in the index's order, with this style): only the
// cards are drawn and encoded, each into a video of its own, and the reel
// is the cards' and the clips' packets one after another (join_videos).
void join_reel(const Reel& reel, const std::vector<std::string>& clips, const RenderStyle& style,
               const OutputOptions& o) {
  if (o.out.empty() || !o.png_frames.empty() || !o.raw.empty() || !o.camera_log.empty())
    throw BadInput("--clips joins them into -o FILE (.mp4 or .webm), with no other output");
  if (clips.size() != reel.clips.size())
    throw BadInput("--clips: " + std::to_string(clips.size()) + " clips for the index's " +
                   std::to_string(reel.clips.size()) + " replays");
  check_joinable(o.out);  // before any card is drawn
  const VideoFormat format = video_format_of(o.out);
  for (const std::string& clip : clips)
    if (video_format_of(clip) != format)
      throw BadInput(clip + ": a clip of another format than " + o.out + "'s");
  auto gl = open_gl(o);
  Compositor compositor(*gl, style, *reel.clips.front());
  CardFiles cards(o.out);
  const std::string extension = fs::path(o.out).extension().string();
  Image image;
  Progress progress("reel", static_cast<int>(2 * reel.clips.size() + 2), !o.quiet);
  int done = 0;
  std::vector<std::string> parts, names;
  // The cards are encoded with this style's settings: what a clip of other
  // settings is told it differs from.
  const std::string settings = std::to_string(style.width) + "x" + std::to_string(style.height) +
                               " at " + std::to_string(style.fps) + " fps";
  auto card = [&](const std::string& title, const std::vector<std::string>& lines, int frames,
                  const std::string& name) {
    OutputOptions one = o;
    one.out = cards.add(extension);
    auto sink = open_sink(one, style);
    compositor.card(title, lines, image);
    for (int k = 0; k < frames; ++k) sink->consume(image);
    sink->finish();
    progress.update(++done);
    parts.push_back(one.out);
    names.push_back("the reel's " + name + " (this style's " + settings + ")");
  };
  card(reel.title.title, reel.title.lines, title_frames(style), "title card");
  for (std::size_t c = 0; c < clips.size(); ++c) {
    card(reel.captions[c].title, reel.captions[c].lines, caption_frames(style),
         "caption card " + std::to_string(c + 1));
    parts.push_back(clips[c]);
    names.push_back(clips[c]);
    progress.update(++done);
  }
  std::vector<std::string> closing = kClosingTitle;
  closing.push_back(made_with(*gl, o));
  card("micro3d", closing, title_frames(style), "closing card");
  join_videos(parts, o.out, names);
  progress.finish();
}

}  // namespace

void run_reel(const std::string& index, const RenderStyle& style, const OutputOptions& o,
              const std::vector<std::string>& clips) {
  if (o.frame_time >= 0) throw BadInput("--frame is for video and compare");
  if (clips.empty()) {
    play_reel(read_reel(index, style), style, o);
  } else {
    join_reel(read_reel(index, style), clips, style, o);
  }
}

}  // namespace micro3d::render
