#include "render/compositor.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "render/director.hpp"
#include "render/hud.hpp"
#include "render/overlay.hpp"
#include "render/overview.hpp"
#include "render/render_error.hpp"
#include "replays/replay_error.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d::render {
namespace {

// cairo over the frame's own pixels: our BGRA top-down layout is ARGB32.
struct FrameCairo {
  cairo_surface_t* surface;
  cairo_t* cr;
  explicit FrameCairo(Image& image)
      : surface(cairo_image_surface_create_for_data(image.pixels.data(), CAIRO_FORMAT_ARGB32,
                                                    image.width, image.height, image.stride)),
        cr(cairo_create(surface)) {}
  ~FrameCairo() {
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    cairo_surface_destroy(surface);
  }
};

// The line between the two views of a split screen.
void draw_divider(cairo_t* cr, const Viewport& right) {
  cairo_save(cr);
  cairo_set_source_rgba(cr, 0.02, 0.03, 0.05, 0.9);
  cairo_rectangle(cr, right.x - 1.5, right.y, 3, right.height);
  cairo_fill(cr);
  cairo_restore(cr);
}

}  // namespace

bool shows_inset(const RenderStyle& style) {
  if (style.inset == InsetMode::kNone) return false;
  return style.inset_forced || style.camera.mode == CameraMode::kDirector;
}

Viewport view_viewport(const Viewport& tile, const View& view) {
  const int x0 = static_cast<int>(std::lround(view.x0 * tile.width));
  const int x1 = static_cast<int>(std::lround(view.x1 * tile.width));
  return {tile.x + x0, tile.y, x1 - x0, tile.height};
}

Viewport inset_viewport(const Viewport& tile, const RenderStyle& style) {
  const int w = std::max(16, static_cast<int>(std::lround(style.inset_fraction * tile.width)));
  const int h = std::max(16, static_cast<int>(std::lround(double(w) * tile.height / tile.width)));
  const int margin = std::max(2, static_cast<int>(std::lround(0.015 * tile.height)));
  return {tile.x + tile.width - w - margin, tile.y + margin, w, h};
}

std::unique_ptr<Clip> load_clip(const std::string& path, const RenderStyle& style, double aspect,
                                int tile_height) {
  replay::Replay replay;
  try {
    replay = replay::load_replay(path);
  } catch (const replay::ReplayError& e) {
    throw BadInput(e.what());
  }
  auto clip = make_clip(std::move(replay), style, aspect, tile_height);
  clip->path = path;
  return clip;
}

// What the HUD and the inset cover of a tile of width/height `aspect`,
// `height` pixels tall, extended to the tile's edges: the panel with the
// event timeline under it, or for a comparison's tile (whose compact label
// may take the tile's width, and is never taller) the full width down to
// the same height; and the inset in its corner.
static std::vector<CoverRect> covered_parts(const RenderStyle& style, const HudState& state,
                                            double aspect, int height, bool tile) {
  const int width = std::max(16, static_cast<int>(std::lround(height * aspect)));
  std::vector<CoverRect> out;
  if (style.show_hud) {
    const HudLayout l = hud_layout(width, height, style.hud, state);
    double right = l.panel.x + l.panel.w, bottom = l.panel.y + l.panel.h;
    if (l.timeline.w > 0)
      right = std::max(right, l.timeline.x + l.timeline.w),
      bottom = std::max(bottom, l.timeline.y + l.timeline.h);
    out.push_back({0, 0, tile ? 1.0 : right / width, bottom / height});
  }
  if (shows_inset(style)) {
    const Viewport inset = inset_viewport({0, 0, width, height}, style);
    out.push_back({double(inset.x) / width, 0, 1, double(inset.y + inset.height) / height});
  }
  return out;
}

namespace {

// The clip's playback (with `ghosts`), frame times and cameras.
void prepare_clip(Clip& clip, const RenderStyle& style, double aspect, int tile_height,
                  GhostUnits ghosts) {
  clip.playback = std::make_unique<Playback>(clip.replay, style, std::move(ghosts));
  clip.times =
      frame_times(*clip.playback, style.fps, style.speed, {style.slowmo, style.slowmo_seconds});
  clip.frames = static_cast<int>(clip.times.size());
  clip.hold = static_cast<int>(std::lround(style.hold_seconds * style.fps));
  CameraStyle camera = style.camera;
  if (!style.show_hud) camera.director.bottom_clearance = 0;  // no footer
  // The panel's size is the clip's (a mixed side's legend rows make it taller).
  camera.director.covered =
      covered_parts(style, clip.playback->hud_at(0), aspect,
                    tile_height > 0 ? tile_height : std::max(16, style.height), tile_height > 0);
  clip.camera = std::make_unique<CameraPath>(camera, *clip.playback, style.fps, clip.times, aspect);
  if (shows_inset(style))
    clip.inset = overview_camera(*clip.playback, style.inset, style.camera.fov_degrees, aspect);
}

}  // namespace

std::unique_ptr<Clip> make_clip(replay::Replay replay, const RenderStyle& style, double aspect,
                                int tile_height) {
  auto clip = std::make_unique<Clip>();
  clip->replay = std::move(replay);
  prepare_clip(*clip, style, aspect, tile_height, {});
  return clip;
}

std::unique_ptr<Clip> make_ghost_clip(GhostOverlay overlay, const RenderStyle& style,
                                      double aspect) {
  auto clip = std::make_unique<Clip>();
  clip->replay = std::move(overlay.merged);
  clip->host = std::make_unique<replay::Replay>(std::move(overlay.host));
  prepare_clip(*clip, style, aspect, 0,
               {clip->host.get(), overlay.ghost_first, overlay.ghost_count, style.ghost_alpha,
                std::move(overlay.ghost_title)});
  return clip;
}

namespace {

// Cell k of the grid that holds `count` tiles.
struct Grid {
  int columns, rows;
  explicit Grid(int count)
      : columns(count <= 1   ? 1
                : count == 2 ? 2
                : count <= 4 ? 2
                             : 3),
        rows((count + columns - 1) / columns) {}
  Viewport cell(int k, int width, int height) const {
    const int c = k % columns, r = k / columns;
    const int x0 = c * width / columns, x1 = (c + 1) * width / columns;
    const int y0 = r * height / rows, y1 = (r + 1) * height / rows;
    // A one-pixel gap between tiles keeps them apart.
    return {x0 + (c > 0), y0 + (r > 0), x1 - x0 - (c > 0), y1 - y0 - (r > 0)};
  }
};

}  // namespace

std::vector<Viewport> grid_viewports(int count, int width, int height) {
  if (count < 1 || count > 9) throw BadInput("a comparison takes 2 to 9 replays");
  const Grid grid(count);
  std::vector<Viewport> out;
  for (int k = 0; k < count; ++k) out.push_back(grid.cell(k, width, height));
  return out;
}

std::vector<Viewport> spare_viewports(int count, int width, int height) {
  if (count < 1 || count > 9) throw BadInput("a comparison takes 2 to 9 replays");
  const Grid grid(count);
  std::vector<Viewport> out;
  for (int k = count; k < grid.columns * grid.rows; ++k) out.push_back(grid.cell(k, width, height));
  return out;
}

Compositor::Compositor(const GlContext& gl, const RenderStyle& style, const Clip& first)
    : style_(style), scene_(gl.gl(), style.width, style.height, style, first.playback->world()) {}

// The last frame shows the skirmish's very end (its outcome), even when the
// end falls between two video frames.
double Compositor::game_time(const Clip& clip, int frame) const {
  return clip.times[std::clamp(frame, 0, clip.frames - 1)];
}

// Each view of a split screen draws the units framed in it (and their
// trails and marks): the groups are far apart, and drawing every unit in
// both halves cost llvmpipe a twelfth of a frame for units it clips.
// Tracers go to every view.
static void split_scene(const SceneFrame& all, const Framing& framing,
                        std::array<SceneFrame, kMaxViews>& out) {
  for (int v = 0; v < framing.view_count; ++v) {
    SceneFrame& f = out[v];
    f.units.clear();
    f.tracers = all.tracers;
    f.im_targets = all.im_targets;
    f.trails.resize(all.trails.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < all.units.size(); ++i) {
      if (framing.unit_view[i] != v) continue;
      f.units.push_back(all.units[i]);
      f.trails[n].side = all.trails[i].side;
      f.trails[n].alpha = all.trails[i].alpha;
      f.trails[n].points.assign(all.trails[i].points.begin(), all.trails[i].points.end());
      ++n;
    }
    f.trails.resize(n);
  }
}

void Compositor::render(const std::vector<Tile>& tiles, Image& out) {
  if (frames_.size() < tiles.size()) frames_.resize(tiles.size()), split_.resize(tiles.size());
  scene_.clear(tiles.size() > 1);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    // A clip that ended holds its last frame.
    const int f = std::min(t.frame, t.clip->frames - 1);
    t.clip->playback->scene_at(game_time(*t.clip, f), frames_[k]);
    const Framing& framing = t.clip->camera->framing(f);
    if (framing.view_count > 1) split_scene(frames_[k], framing, split_[k]);
    const Viewport inset = inset_viewport(t.viewport, style_);
    for (int v = 0; v < framing.view_count; ++v)
      scene_.draw(framing.view_count > 1 ? split_[k][v] : frames_[k], framing.views[v].camera,
                  view_viewport(t.viewport, framing.views[v]), style_.min_unit_pixels,
                  t.clip->inset ? &inset : nullptr);
  }
  scene_.read(out);
  FrameCairo fc(out);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    const int last = t.clip->frames - 1;
    const int f = std::min(t.frame, last);
    const Framing& framing = t.clip->camera->framing(f);
    for (int v = 0; v < framing.view_count; ++v)
      draw_overlay(fc.cr, view_viewport(t.viewport, framing.views[v]),
                   framing.view_count > 1 ? split_[k][v] : frames_[k], framing.views[v].camera,
                   style_);
    for (int v = 1; v < framing.view_count; ++v)
      draw_divider(fc.cr, view_viewport(t.viewport, framing.views[v]));
    if (t.clip->inset)
      draw_inset(fc.cr, t.viewport, inset_viewport(t.viewport, style_), *t.clip->inset, framing,
                 frames_[k], style_, inset_ground(*t.clip, inset_viewport(t.viewport, style_)));
    if (t.label == Label::kNone || !style_.show_hud) continue;
    HudState hud = t.clip->playback->hud_at(game_time(*t.clip, f));
    // Slow motion shows: the game time this frame advances, against the usual.
    if (f + 1 < t.clip->frames) {
      const double step = (t.clip->times[f + 1] - t.clip->times[f]) * style_.fps / style_.speed;
      if (step < 0.999) hud.relative_speed = std::round(step * 1000) / 1000;
    }
    if (t.frame < last) hud.outcome.clear();
    cairo_save(fc.cr);
    cairo_rectangle(fc.cr, t.viewport.x, t.viewport.y, t.viewport.width, t.viewport.height);
    cairo_clip(fc.cr);
    cairo_translate(fc.cr, t.viewport.x, t.viewport.y);
    if (t.label == Label::kHud)
      draw_hud(fc.cr, t.viewport.width, t.viewport.height, hud, style_.hud);
    else
      draw_tile_label(fc.cr, t.viewport.width, t.viewport.height, hud, style_.hud);
    cairo_restore(fc.cr);
  }
  for (const Viewport& v : spare_cells_) {
    cairo_save(fc.cr);
    cairo_rectangle(fc.cr, v.x, v.y, v.width, v.height);
    cairo_clip(fc.cr);
    cairo_translate(fc.cr, v.x, v.y);
    draw_card(fc.cr, v.width, v.height, spare_title_, spare_lines_, style_.hud);
    cairo_restore(fc.cr);
  }
}

cairo_surface_t* Compositor::inset_ground(const Clip& clip, const Viewport& inset) {
  for (const InsetGround& g : inset_grounds_)
    if (g.clip == &clip && g.width == inset.width && g.height == inset.height)
      return g.surface.get();
  InsetGround g;
  g.clip = &clip, g.width = inset.width, g.height = inset.height;
  g.surface.reset(
      make_inset_ground(inset.width, inset.height, *clip.inset, clip.playback->world(), style_));
  inset_grounds_.push_back(std::move(g));
  return inset_grounds_.back().surface.get();
}

void Compositor::card(const std::string& title, const std::vector<std::string>& lines, Image& out) {
  if (out.width != style_.width || out.height != style_.height)
    out = Image(style_.width, style_.height);
  FrameCairo fc(out);
  draw_card(fc.cr, out.width, out.height, title, lines, style_.hud);
}

void Compositor::set_spare_card(std::vector<Viewport> cells, std::string title,
                                std::vector<std::string> lines) {
  spare_cells_ = std::move(cells);
  spare_title_ = std::move(title);
  spare_lines_ = std::move(lines);
}

}  // namespace micro3d::render
