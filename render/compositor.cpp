#include "render/compositor.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "render/hud.hpp"
#include "render/overlay.hpp"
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

}  // namespace

std::unique_ptr<Clip> load_clip(const std::string& path, const RenderStyle& style) {
  auto clip = std::make_unique<Clip>();
  clip->path = path;
  try {
    clip->replay = replay::load_replay(path);
  } catch (const replay::ReplayError& e) {
    throw BadInput(e.what());
  }
  clip->playback = std::make_unique<Playback>(clip->replay, style);
  clip->frames =
      static_cast<int>(std::floor(clip->playback->duration() / style.speed * style.fps + 1e-9)) + 1;
  clip->hold = static_cast<int>(std::lround(style.hold_seconds * style.fps));
  clip->camera = std::make_unique<CameraPath>(style.camera, *clip->playback, style.fps, style.speed,
                                              clip->frames);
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
  if (frame >= clip.frames - 1) return clip.playback->duration();
  return frame * style_.speed / style_.fps;
}

void Compositor::render(const std::vector<Tile>& tiles, Image& out) {
  if (frames_.size() < tiles.size()) frames_.resize(tiles.size());
  scene_.clear(tiles.size() > 1);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    // A clip that ended holds its last frame.
    const int f = std::min(t.frame, t.clip->frames - 1);
    t.clip->playback->scene_at(game_time(*t.clip, f), frames_[k]);
    scene_.draw(frames_[k], t.clip->camera->at(f), t.viewport);
  }
  scene_.read(out);
  FrameCairo fc(out);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    const int last = t.clip->frames - 1;
    const int f = std::min(t.frame, last);
    draw_overlay(fc.cr, t.viewport, frames_[k], t.clip->camera->at(f), style_);
    if (t.label == Label::kNone || !style_.show_hud) continue;
    HudState hud = t.clip->playback->hud_at(game_time(*t.clip, f));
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
