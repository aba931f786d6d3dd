#include "render/paths.hpp"

#include "render/text_fit.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>

#include "base/atomic_file.hpp"
#include "base/text_formats.hpp"
#include "render/output_target.hpp"
#include "render/render_error.hpp"
#include "replays/replay_error.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d::render {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The figure's bands, in pixels: margins, the title above, the legend below.
constexpr double kMargin = 56, kTitle = 44, kLegend = 84, kGap = 40;

// A unit's last tick drawn: its death's, else the last.
int last_tick(const replay::Replay& r, int unit) {
  for (const replay::Death& d : r.deaths)
    if (d.unit == unit) return d.tick;
  return static_cast<int>(r.frames.size()) - 1;
}

Eigen::Vector3d at_tick(const replay::Replay& r, int unit, int tick) {
  const replay::Frame& f = r.frames[tick];
  return {f.px[unit], f.py[unit], f.pz[unit]};
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set(cairo_t* cr, const Rgb& c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void text(cairo_t* cr, const RenderStyle& style, const std::string& s, double x, double y,
          double size, bool bold, double align = 0) {
  cairo_select_font_face(cr, style.hud.font.empty() ? "sans-serif" : style.hud.font.c_str(),
                         CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

// A title line fitted to the figure's width (render/text_fit.hpp): set
// smaller, down to 9 px, then shortened with an ellipsis, never cut at the
// edge.
void title_line(cairo_t* cr, const RenderStyle& style, const std::string& s, double y, double size,
                bool bold, double width) {
  TextLine line;
  fit_text(cr, style.hud.font, s, bold, size, width, 9 / size, line);
  show_text(cr, style.hud.font, line, kMargin, y);
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.0f", v);
  return s;
}

void cross(cairo_t* cr, const Eigen::Vector2d& p, double r) {
  cairo_move_to(cr, p.x() - r, p.y() - r);
  cairo_line_to(cr, p.x() + r, p.y() + r);
  cairo_move_to(cr, p.x() - r, p.y() + r);
  cairo_line_to(cr, p.x() + r, p.y() - r);
}

// A panel's frame and a few labelled ticks along its axes.
void axes(cairo_t* cr, const RenderStyle& style, const HudRect& r, double lo_x, double hi_x,
          double lo_y, double hi_y, const std::string& x_name, const std::string& y_name) {
  cairo_set_line_width(cr, 1);
  set(cr, {0.75, 0.77, 0.80});
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  cairo_stroke(cr);
  set(cr, {0.35, 0.37, 0.40});
  for (int k = 0; k <= 4; ++k) {
    const double f = k / 4.0;
    text(cr, style, number(lo_x + f * (hi_x - lo_x)), r.x + f * r.w, r.y + r.h + 15, 11, false,
         0.5);
    text(cr, style, number(lo_y + f * (hi_y - lo_y)), r.x - 6, r.y + r.h - f * r.h + 4, 11, false,
         1);
  }
  text(cr, style, x_name, r.x + r.w, r.y + r.h + 30, 11, false, 1);
  text(cr, style, y_name, r.x + 4, r.y + 14, 11, true);
}

void draw(cairo_t* cr, const replay::Replay& r, const RenderStyle& style, const PathsFigure& fig) {
  set(cr, {0.98, 0.98, 0.97});
  cairo_paint(cr);
  const double length = std::max(1, static_cast<int>(r.frames.size()) - 1);
  // Two lines: the skirmish, then who fought (the sides' descriptions name
  // chromosomes and roles, and run long).
  const double line_width = fig.width - 2 * kMargin;
  set(cr, {0.1, 0.1, 0.12});
  title_line(cr, style, r.meta.scenario + ", seed " + std::to_string(r.meta.seed),
             kMargin * 0.5 + 14, 16, true, line_width);
  title_line(
      cr, style,
      replay::side_description(r.meta, 0) + " against " + replay::side_description(r.meta, 1),
      kMargin * 0.5 + 34, 13, false, line_width);
  const std::string across = fig.across_is_y ? "y" : "x", up = fig.across_is_y ? "x" : "y";
  axes(cr, style, fig.top, fig.a0, fig.a0 + fig.top.w / fig.scale, fig.b0,
       fig.b0 + fig.top.h / fig.scale, across, "top view (" + up + " up)");
  axes(cr, style, fig.side, fig.a0, fig.a0 + fig.side.w / fig.scale, fig.z0,
       fig.z0 + fig.side.h / fig.z_scale, across, "side view (altitude up)");
  // About 120 segments a unit: the colour changes smoothly and the SVG
  // stays small.
  const int stride = std::max(1, static_cast<int>(r.frames.size()) / 120);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const bool side_view : {false, true}) {
    const HudRect& panel = side_view ? fig.side : fig.top;
    cairo_save(cr);
    cairo_rectangle(cr, panel.x, panel.y, panel.w, panel.h);
    cairo_clip(cr);
    auto at = [&](const Eigen::Vector3d& p) { return side_view ? fig.side_at(p) : fig.top_at(p); };
    // The opponent first, so the player's lines stay on top.
    for (int side = 1; side >= 0; --side) {
      cairo_set_line_width(cr, side == 0 ? style.paths_line_width : 0.6 * style.paths_line_width);
      for (int u = 0; u < static_cast<int>(r.meta.units.size()); ++u) {
        if ((r.meta.units[u].side & 1) != side) continue;
        const int end = last_tick(r, u);
        for (int t = 0; t < end; t += stride) {
          const int next = std::min(end, t + stride);
          const Eigen::Vector2d a = at(at_tick(r, u, t)), b = at(at_tick(r, u, next));
          set(cr, paths_colour(style, side, (t + next) / 2.0 / length), side == 0 ? 1.0 : 0.7);
          cairo_move_to(cr, a.x(), a.y());
          cairo_line_to(cr, b.x(), b.y());
          cairo_stroke(cr);
        }
        const Eigen::Vector2d start = at(at_tick(r, u, 0));
        set(cr, paths_colour(style, side, 0));
        cairo_set_line_width(cr, 1);
        cairo_arc(cr, start.x(), start.y(), 3, 0, 2 * std::numbers::pi);
        cairo_stroke(cr);
        cairo_set_line_width(cr, side == 0 ? style.paths_line_width : 0.6 * style.paths_line_width);
      }
    }
    // Deaths over every line: a cross in the side's colour, outlined.
    for (const replay::Death& d : r.deaths) {
      const Eigen::Vector2d p = at(at_tick(r, d.unit, d.tick));
      cross(cr, p, 6);
      cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
      cairo_set_line_width(cr, 4.5);
      cairo_stroke(cr);
      cross(cr, p, 6);
      set(cr, style.hud.side_colours[r.meta.units[d.unit].side & 1]);
      cairo_set_line_width(cr, 2.5);
      cairo_stroke(cr);
    }
    cairo_restore(cr);
  }
  // The legend: each side's time ramp with the skirmish's start and end,
  // and the death mark.
  const double ly = fig.height - kMargin - kLegend + 46;
  const double bar_w = 220, duration = length * r.meta.dt;
  for (int side = 0; side < 2; ++side) {
    const double x = kMargin + side * (bar_w + 170);
    for (int k = 0; k < 64; ++k) {
      set(cr, paths_colour(style, side, (k + 0.5) / 64));
      cairo_rectangle(cr, x + k * bar_w / 64, ly, bar_w / 64 + 0.5, 10);
      cairo_fill(cr);
    }
    set(cr, {0.2, 0.2, 0.22});
    text(cr, style, replay::side_units(r.meta, side), x, ly - 6, 12, true);
    text(cr, style, "0 s", x, ly + 24, 11, false);
    text(cr, style, number(duration) + " s", x + bar_w, ly + 24, 11, false, 1);
  }
  const Eigen::Vector2d mark(kMargin + 2 * (bar_w + 170) + 8, ly + 5);
  cross(cr, mark, 6);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  cairo_set_line_width(cr, 2.5);
  cairo_stroke(cr);
  set(cr, {0.2, 0.2, 0.22});
  text(cr, style, "death", mark.x() + 14, ly + 10, 12, false);
}

}  // namespace

Eigen::Vector2d PathsFigure::top_at(const Eigen::Vector3d& p) const {
  const double a = across_is_y ? p.y() : p.x(), b = across_is_y ? p.x() : p.y();
  return {top.x + (a - a0) * scale, top.y + top.h - (b - b0) * scale};
}

Eigen::Vector2d PathsFigure::side_at(const Eigen::Vector3d& p) const {
  const double a = across_is_y ? p.y() : p.x();
  return {side.x + (a - a0) * scale, side.y + side.h - (p.z() - z0) * z_scale};
}

PathsFigure paths_figure(const replay::Replay& r, const RenderStyle& style) {
  PathsFigure fig;
  fig.width = style.paths_width, fig.height = style.paths_height;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
  for (int u = 0; u < static_cast<int>(r.meta.units.size()); ++u)
    for (int t = 0, end = last_tick(r, u); t <= end; ++t) {
      lo = lo.cwiseMin(at_tick(r, u, t));
      hi = hi.cwiseMax(at_tick(r, u, t));
    }
  if (!(lo.x() <= hi.x())) lo = hi = Eigen::Vector3d::Zero();
  // A little room round what the units covered, and never a flat range.
  const Eigen::Vector3d pad = ((hi - lo) * 0.05).cwiseMax(Eigen::Vector3d::Constant(50));
  lo -= pad, hi += pad;
  lo.z() = std::min(lo.z(), 0.0);
  const double w = fig.width - 2 * kMargin, h = fig.height - 2 * kMargin - kTitle - kLegend - kGap;
  const double top_h = h * (1 - style.paths_side_fraction), side_h = h - top_h;
  fig.across_is_y = hi.y() - lo.y() > hi.x() - lo.x();
  const int a = fig.across_is_y ? 1 : 0, b = 1 - a;
  // One scale across and up (the top view keeps its shape), as large as fits.
  fig.scale = std::min(w / (hi[a] - lo[a]), top_h / (hi[b] - lo[b]));
  const double used_w = fig.scale * (hi[a] - lo[a]), used_h = fig.scale * (hi[b] - lo[b]);
  fig.top = {kMargin + (w - used_w) / 2, kMargin + kTitle + (top_h - used_h) / 2, used_w, used_h};
  fig.side = {fig.top.x, kMargin + kTitle + top_h + kGap, used_w, side_h};
  fig.a0 = lo[a], fig.b0 = lo[b], fig.z0 = lo.z();
  fig.z_scale = side_h / (hi.z() - lo.z());
  return fig;
}

Rgb paths_colour(const RenderStyle& style, int side, double f) {
  // From a pale tint of the side's colour to a deep shade of it.
  const Rgb& c = style.hud.side_colours[side & 1];
  f = std::clamp(f, 0.0, 1.0);
  auto mix = [](double a, double b, double t) { return a + (b - a) * t; };
  const Rgb pale{mix(c.r, 1, 0.7), mix(c.g, 1, 0.7), mix(c.b, 1, 0.7)};
  const Rgb deep{c.r * 0.35, c.g * 0.35, c.b * 0.35};
  return {mix(pale.r, deep.r, f), mix(pale.g, deep.g, f), mix(pale.b, deep.b, f)};
}

std::string draw_paths(const replay::Replay& r, const RenderStyle& style, bool svg) {
  const PathsFigure fig = paths_figure(r, style);
  std::string bytes;
  cairo_surface_t* surface =
      svg ? cairo_svg_surface_create_for_stream(append_to_string, &bytes, fig.width, fig.height)
          : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, fig.width, fig.height);
  if (svg) cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
  cairo_t* cr = cairo_create(surface);
  draw(cr, r, style, fig);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  if (svg) cairo_surface_finish(surface);
  cairo_status_t status = drawn == CAIRO_STATUS_SUCCESS ? cairo_surface_status(surface) : drawn;
  if (!svg && status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_write_to_png_stream(surface, append_to_string, &bytes);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw RenderFailure(std::string("cairo: cannot draw the paths: ") +
                        cairo_status_to_string(status));
  return bytes;
}

void run_paths(const std::string& path, const RenderStyle& style, const std::string& out) {
  const std::string extension = lower_extension(out);
  if (extension != ".svg" && extension != ".png")
    throw BadInput(out + ": paths writes .svg or .png");
  replay::Replay r;
  try {
    r = replay::load_replay(path);
  } catch (const replay::ReplayError& e) {
    throw BadInput(e.what());
  }
  std::unique_ptr<AtomicFile> file = create_output(out, extension);
  const std::string bytes = draw_paths(r, style, extension == ".svg");
  std::FILE* f = std::fopen(file->temporary_path().c_str(), "wb");
  if (!f) throw IoError(out + ": cannot write the figure");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !written) throw IoError(out + ": cannot write the figure");
  file->commit();
}

}  // namespace micro3d::render
