#include "report/matrix_figure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "report/cairo_support.hpp"

namespace micro3d::report {
namespace {

constexpr double kRefWidth = 800, kRefHeight = 700;
constexpr double kMarginLeft = 84, kMarginRight = 150, kMarginTop = 52, kMarginBottom = 70;
constexpr double kTickFont = 13, kLabelFont = 15, kTitleFont = 17;
constexpr double kBarWidth = 22, kBarGap = 26;

// Axis ticks at whole values: the nice steps (1, 2, 5, ...), at least 1.
std::vector<int> integer_ticks(const std::vector<int>& values) {
  if (values.empty()) return {};
  const Ticks t = nice_ticks(values.front(), std::max(values.back(), values.front() + 1));
  const double step = t.values.size() > 1 ? std::max(1.0, t.values[1] - t.values[0]) : 1;
  std::vector<int> ticks;
  for (int v : values)
    if (std::fmod(v, step) == 0) ticks.push_back(v);
  return ticks;
}

void check(const MatrixFigure& f, int width, int height) {
  if (width < 100 || height < 100 || width > 20000 || height > 20000)
    throw std::invalid_argument("matrix figure: size out of range");
  if (f.values.size() != f.rows.size() * f.columns.size())
    throw std::invalid_argument("matrix figure: values do not fill rows x columns");
  if (!(f.limit > 0) || !std::isfinite(f.limit))
    throw std::invalid_argument("matrix figure: the colour limit must be above 0");
}

struct Frame {
  double left, top, right, bottom;
  double cell_w, cell_h;
};

void draw_axis(cairo_t* cr, const MatrixFigure& f, const Frame& a, double s) {
  set_font(cr, kTickFont * s);
  const double dh = digit_height(cr), tick = 5 * s, gap = 4 * s;
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, std::max(1.0, std::round(s)));
  double widest = 0;
  for (int v : integer_ticks(f.columns)) {
    const auto k = std::find(f.columns.begin(), f.columns.end(), v) - f.columns.begin();
    const double x = a.left + (k + 0.5) * a.cell_w;
    cairo_move_to(cr, x, a.bottom);
    cairo_line_to(cr, x, a.bottom + tick);
    const std::string t = std::to_string(v);
    show_text_at(cr, t, x - text_width(cr, t) / 2, a.bottom + tick + gap + dh);
  }
  for (int v : integer_ticks(f.rows)) {
    const auto k = std::find(f.rows.begin(), f.rows.end(), v) - f.rows.begin();
    const double y = a.bottom - (k + 0.5) * a.cell_h;
    cairo_move_to(cr, a.left, y);
    cairo_line_to(cr, a.left - tick, y);
    const std::string t = std::to_string(v);
    widest = std::max(widest, text_width(cr, t));
    show_text_at(cr, t, a.left - tick - gap - text_width(cr, t), y + dh / 2);
  }
  cairo_stroke(cr);
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_stroke(cr);

  set_font(cr, kLabelFont * s);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  show_text_at(cr, f.x_label, (a.left + a.right) / 2 - text_width(cr, f.x_label) / 2,
               a.bottom + tick + gap + dh + 10 * s + fe.ascent);
  const double baseline = std::max(fe.ascent, a.left - tick - gap - widest - 10 * s - fe.descent);
  cairo_save(cr);
  cairo_translate(cr, baseline, (a.top + a.bottom) / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  show_text_at(cr, f.y_label, -text_width(cr, f.y_label) / 2, 0);
  cairo_restore(cr);
  if (!f.title.empty()) {
    // Within the matrix's width: wider, it would run into the colour bar's
    // label above the bar, so a long title is set smaller.
    set_font(cr, kTitleFont * s);
    const double room = a.right - a.left, wide = text_width(cr, f.title);
    if (wide > room) set_font(cr, kTitleFont * s * std::max(0.6, room / wide));
    cairo_font_extents(cr, &fe);
    show_text_at(cr, f.title, (a.left + a.right) / 2 - text_width(cr, f.title) / 2,
                 a.top - 10 * s - fe.descent);
  }
}

void draw_colour_bar(cairo_t* cr, const MatrixFigure& f, const Frame& a, double s) {
  const double x = a.right + kBarGap * s, w = kBarWidth * s;
  const double top = a.top, bottom = a.bottom;
  const int steps = 100;
  for (int k = 0; k < steps; ++k) {
    const double v = f.limit * (1 - 2.0 * (k + 0.5) / steps);
    const Rgb c = matrix_colour(f, v);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    const double y0 = top + (bottom - top) * k / steps, y1 = top + (bottom - top) * (k + 1) / steps;
    cairo_rectangle(cr, x, y0, w, y1 - y0 + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, std::max(1.0, std::round(s)));
  cairo_rectangle(cr, x, top, w, bottom - top);
  cairo_stroke(cr);
  set_font(cr, kTickFont * s);
  const double dh = digit_height(cr);
  char text[32];
  const double marks[3] = {f.limit, 0, -f.limit};
  for (int k = 0; k < 3; ++k) {
    const double y = top + (bottom - top) * k / 2.0;
    cairo_move_to(cr, x + w, y);
    cairo_line_to(cr, x + w + 4 * s, y);
    cairo_stroke(cr);
    std::snprintf(text, sizeof text, "%+.2g", marks[k]);
    show_text_at(cr, marks[k] == 0 ? "0" : text, x + w + 7 * s, y + dh / 2);
  }
  // The ends' meanings above and below the bar, its name along it.
  show_text_at(cr, f.high_label, x + w / 2 - text_width(cr, f.high_label) / 2, top - 8 * s);
  show_text_at(cr, f.low_label, x + w / 2 - text_width(cr, f.low_label) / 2,
               bottom + 8 * s + dh + 2 * s);
  if (!f.bar_label.empty()) {
    cairo_save(cr);
    cairo_translate(cr, x + w + 44 * s, (top + bottom) / 2);
    cairo_rotate(cr, -std::numbers::pi / 2);
    show_text_at(cr, f.bar_label, -text_width(cr, f.bar_label) / 2, 0);
    cairo_restore(cr);
  }
}

void draw_matrix(cairo_t* cr, const MatrixFigure& f, int width, int height) {
  const double s = std::min(width / kRefWidth, height / kRefHeight);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  Frame a;
  a.left = std::round(kMarginLeft * s);
  a.top = std::round(kMarginTop * s);
  a.right = std::round(width - kMarginRight * s);
  a.bottom = std::round(height - kMarginBottom * s);
  const int nr = static_cast<int>(f.rows.size()), nc = static_cast<int>(f.columns.size());
  a.cell_w = nc > 0 ? (a.right - a.left) / nc : 0;
  a.cell_h = nr > 0 ? (a.bottom - a.top) / nr : 0;
  cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);  // no cell: light grey
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_fill(cr);
  for (int r = 0; r < nr; ++r) {
    for (int c = 0; c < nc; ++c) {
      const double v = f.values[static_cast<std::size_t>(r) * nc + c];
      if (!std::isfinite(v)) continue;
      const Rgb colour = matrix_colour(f, v);
      cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
      // A hair wider than the cell: no seams between neighbours.
      cairo_rectangle(cr, a.left + c * a.cell_w, a.bottom - (r + 1) * a.cell_h, a.cell_w + 0.5,
                      a.cell_h + 0.5);
      cairo_fill(cr);
    }
  }
  if (f.diagonal && nr > 0 && nc > 0) {
    // Through the cells whose column equals their row (the same generation).
    cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 0.6);
    cairo_set_line_width(cr, 1.2 * s);
    const double dash = 4 * s;
    cairo_set_dash(cr, &dash, 1, 0);
    bool pen = false;
    for (int c = 0; c < nc; ++c) {
      const auto r = std::find(f.rows.begin(), f.rows.end(), f.columns[c]) - f.rows.begin();
      if (r >= nr) continue;
      const double x = a.left + (c + 0.5) * a.cell_w, y = a.bottom - (r + 0.5) * a.cell_h;
      pen ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
      pen = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  draw_axis(cr, f, a, s);
  draw_colour_bar(cr, f, a, s);
}

}  // namespace

Rgb matrix_colour(const MatrixFigure& f, double value) {
  const double t = std::clamp(value / f.limit, -1.0, 1.0);
  const Rgb& end = t >= 0 ? f.high : f.low;
  const double w = std::fabs(t);
  return {1 + (end.r - 1) * w, 1 + (end.g - 1) * w, 1 + (end.b - 1) * w};
}

void write_matrix_figure(const MatrixFigure& figure, const std::string& path, FigureFormat format,
                         int width, int height) {
  check(figure, width, height);
  write_file_atomically(
      path, render_with_cairo(format, width, height, figure.title, path,
                              [&](cairo_t* cr) { draw_matrix(cr, figure, width, height); }));
}

}  // namespace micro3d::report
