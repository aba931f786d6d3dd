#include "report/figure.hpp"

#include "base/atomic_file.hpp"
#include "base/text_formats.hpp"
#include "report/cairo_support.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace micro3d::report {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMinSide = 100, kMaxSide = 20000;

// Sizes at the reference image of 800 x 600; everything scales with the
// smaller ratio so a larger image is the same figure, not a smaller-looking one.
constexpr double kRefWidth = 800, kRefHeight = 600;
constexpr double kMarginLeft = 80, kMarginRight = 24, kMarginTop = 48, kMarginBottom = 64;
constexpr double kInset = 10;
constexpr double kTickFont = 13, kLabelFont = 15, kTitleFont = 17, kLegendFont = 13;
constexpr double kTickLength = 5, kTickGap = 4, kLabelGap = 10;
constexpr double kMarkerRadius = 4.2, kSeriesLine = 1.6, kMarkerEdge = 0.8, kErrorLine = 1.2;
constexpr double kErrorCap = 3;
constexpr double kLegendPad = 8, kLegendMargin = 10, kLegendSwatch = 30, kLegendGap = 6;
constexpr double kLegendColumnGap = 14;

double scale_of(int width, int height) {
  return std::min(width / kRefWidth, height / kRefHeight);
}

void set_colour(cairo_t* cr, const Rgb& c, double alpha = 1) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

Rgb darker(const Rgb& c) {
  return {c.r * 0.6, c.g * 0.6, c.b * 0.6};
}

// A 1-pixel line drawn on a pixel boundary smears over two pixel rows; half a
// pixel off it is one sharp row in the PNG (the SVG does not care).
double crisp(double v, double line_width) {
  const int w = static_cast<int>(std::lround(line_width));
  return w % 2 == 1 ? std::floor(v) + 0.5 : std::round(v);
}

enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kCross };

Marker marker_of(int series_index) {
  return static_cast<Marker>(series_index % 5);
}

// Similar visual weight for every shape: each is sized to about the circle's
// area rather than to the same bounding box.
void draw_marker(cairo_t* cr, Marker m, double x, double y, double r, const Rgb& colour, double s) {
  cairo_new_path(cr);
  switch (m) {
    case Marker::kCircle:
      cairo_arc(cr, x, y, r, 0, 2 * kPi);
      break;
    case Marker::kSquare: {
      const double h = r * 0.89;
      cairo_rectangle(cr, x - h, y - h, 2 * h, 2 * h);
      break;
    }
    case Marker::kTriangle: {
      const double R = r * 1.35;
      cairo_move_to(cr, x, y - R);
      cairo_line_to(cr, x + R * 0.866, y + R * 0.5);
      cairo_line_to(cr, x - R * 0.866, y + R * 0.5);
      cairo_close_path(cr);
      break;
    }
    case Marker::kDiamond: {
      const double R = r * 1.25;
      cairo_move_to(cr, x, y - R);
      cairo_line_to(cr, x + R, y);
      cairo_line_to(cr, x, y + R);
      cairo_line_to(cr, x - R, y);
      cairo_close_path(cr);
      break;
    }
    case Marker::kCross: {
      // Stroked only: a filled cross would read as a blob at this size.
      const double a = r * 1.05;
      cairo_move_to(cr, x - a, y - a);
      cairo_line_to(cr, x + a, y + a);
      cairo_move_to(cr, x - a, y + a);
      cairo_line_to(cr, x + a, y - a);
      set_colour(cr, colour);
      cairo_set_line_width(cr, 2.0 * s);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
      return;
    }
  }
  set_colour(cr, colour);
  cairo_fill_preserve(cr);
  set_colour(cr, darker(colour));
  cairo_set_line_width(cr, kMarkerEdge * s);
  cairo_stroke(cr);
}

bool in_range(const Figure& f, double x, double y) {
  const double ex = (f.x_max - f.x_min) * 1e-12, ey = (f.y_max - f.y_min) * 1e-12;
  return std::isfinite(x) && std::isfinite(y) && x >= f.x_min - ex && x <= f.x_max + ex &&
         y >= f.y_min - ey && y <= f.y_max + ey;
}

bool finite(const std::pair<double, double>& p) {
  return std::isfinite(p.first) && std::isfinite(p.second);
}

bool has_line(Series::Style s) {
  return s == Series::kLine || s == Series::kPointsAndLine;
}
bool has_markers(Series::Style s) {
  return s != Series::kLine;
}

void draw_series(cairo_t* cr, const Figure& f, const PlotArea& a, const Series& series, int index,
                 const Rgb& colour, double s) {
  if (has_line(series.style)) {
    cairo_new_path(cr);
    bool pen_down = false;
    for (const auto& p : series.points) {
      if (!finite(p)) {  // a gap, not a jump to somewhere arbitrary
        pen_down = false;
        continue;
      }
      const double x = a.x_px(f, p.first), y = a.y_px(f, p.second);
      if (pen_down) {
        cairo_line_to(cr, x, y);
      } else {
        cairo_move_to(cr, x, y);
        pen_down = true;
      }
    }
    set_colour(cr, colour);
    cairo_set_line_width(cr, kSeriesLine * s);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
  }
  if (series.style == Series::kErrorBars) {
    cairo_new_path(cr);
    const double cap = kErrorCap * s;
    for (std::size_t i = 0; i < series.points.size(); ++i) {
      const auto& p = series.points[i];
      if (!in_range(f, p.first, p.second)) continue;
      const double x = a.x_px(f, p.first), y = a.y_px(f, p.second);
      const double ex = std::fabs(series.errors[i].first), ey = std::fabs(series.errors[i].second);
      if (ex > 0 && std::isfinite(ex)) {
        const double x0 = a.x_px(f, p.first - ex), x1 = a.x_px(f, p.first + ex);
        cairo_move_to(cr, x0, y);
        cairo_line_to(cr, x1, y);
        cairo_move_to(cr, x0, y - cap);
        cairo_line_to(cr, x0, y + cap);
        cairo_move_to(cr, x1, y - cap);
        cairo_line_to(cr, x1, y + cap);
      }
      if (ey > 0 && std::isfinite(ey)) {
        const double y0 = a.y_px(f, p.second - ey), y1 = a.y_px(f, p.second + ey);
        cairo_move_to(cr, x, y0);
        cairo_line_to(cr, x, y1);
        cairo_move_to(cr, x - cap, y0);
        cairo_line_to(cr, x + cap, y0);
        cairo_move_to(cr, x - cap, y1);
        cairo_line_to(cr, x + cap, y1);
      }
    }
    set_colour(cr, colour);
    cairo_set_line_width(cr, kErrorLine * s);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_stroke(cr);
  }
  if (has_markers(series.style)) {
    const Marker m = marker_of(index);
    for (const auto& p : series.points)
      if (in_range(f, p.first, p.second))
        draw_marker(cr, m, a.x_px(f, p.first), a.y_px(f, p.second), kMarkerRadius * s, colour, s);
  }
}

void draw_swatch(cairo_t* cr, const Series& series, int index, const Rgb& colour, double x0,
                 double yc, double s) {
  const double w = kLegendSwatch * s, xc = x0 + w / 2;
  if (has_line(series.style)) {
    cairo_new_path(cr);
    cairo_move_to(cr, x0, yc);
    cairo_line_to(cr, x0 + w, yc);
    set_colour(cr, colour);
    cairo_set_line_width(cr, kSeriesLine * s);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_stroke(cr);
  }
  if (series.style == Series::kErrorBars) {
    const double h = kLegendFont * s * 0.6, cap = kErrorCap * s;  // within its row
    cairo_new_path(cr);
    cairo_move_to(cr, xc, yc - h);
    cairo_line_to(cr, xc, yc + h);
    cairo_move_to(cr, xc - cap, yc - h);
    cairo_line_to(cr, xc + cap, yc - h);
    cairo_move_to(cr, xc - cap, yc + h);
    cairo_line_to(cr, xc + cap, yc + h);
    set_colour(cr, colour);
    cairo_set_line_width(cr, kErrorLine * s);
    cairo_stroke(cr);
  }
  if (has_markers(series.style))
    draw_marker(cr, marker_of(index), xc, yc, kMarkerRadius * s, colour, s);
}

struct LegendLayout {
  std::vector<int> entries;  // series indices with a label
  int rows = 0, columns = 0;
  std::vector<double> column_width;  // swatch + gap + widest label
  double row_height = 0, width = 0, height = 0;
};

// `columns` is a minimum: more are used when the rows would not fit the frame.
LegendLayout legend_layout(cairo_t* cr, const Figure& f, const PlotArea& a, double s, int columns) {
  LegendLayout l;
  for (int i = 0; i < static_cast<int>(f.series.size()); ++i)
    if (!f.series[i].label.empty()) l.entries.push_back(i);
  if (l.entries.empty()) return l;
  set_font(cr, kLegendFont * s);
  l.row_height = kLegendFont * s * 1.55;
  const double room = (a.bottom - a.top) - 2 * (kLegendMargin + kLegendPad) * s;
  const int n = static_cast<int>(l.entries.size());
  const int max_rows = std::max(1, static_cast<int>(room / l.row_height));
  l.columns = std::min(n, std::max(columns, (n + max_rows - 1) / max_rows));
  l.rows = (n + l.columns - 1) / l.columns;
  l.columns = (n + l.rows - 1) / l.rows;  // no empty last column
  l.column_width.assign(l.columns, 0);
  for (int k = 0; k < n; ++k) {
    const double w =
        (kLegendSwatch + kLegendGap) * s + text_width(cr, f.series[l.entries[k]].label);
    l.column_width[k / l.rows] = std::max(l.column_width[k / l.rows], w);
  }
  l.width = 2 * kLegendPad * s + (l.columns - 1) * kLegendColumnGap * s;
  for (double w : l.column_width) l.width += w;
  l.height = 2 * kLegendPad * s + l.rows * l.row_height;
  return l;
}

// How much of the data a legend box at (x, y) would hide: markers under it
// and samples along the lines.
int legend_cover(const Figure& f, const PlotArea& a, double x, double y, double w, double h,
                 double s) {
  const double r = kMarkerRadius * s * 1.5;
  auto covered = [&](double px, double py) {
    return px >= x - r && px <= x + w + r && py >= y - r && py <= y + h + r;
  };
  int count = 0;
  for (const Series& series : f.series) {
    const auto& pts = series.points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!finite(pts[i])) continue;
      const double px = a.x_px(f, pts[i].first), py = a.y_px(f, pts[i].second);
      if (has_markers(series.style) && in_range(f, pts[i].first, pts[i].second) && covered(px, py))
        count += 4;
      if (has_line(series.style) && i + 1 < pts.size() && finite(pts[i + 1])) {
        const double qx = a.x_px(f, pts[i + 1].first), qy = a.y_px(f, pts[i + 1].second);
        for (int k = 1; k < 8; ++k)
          if (covered(px + (qx - px) * k / 8, py + (qy - py) * k / 8)) ++count;
      }
    }
  }
  return count;
}

void draw_legend(cairo_t* cr, const Figure& f, const PlotArea& a, const std::vector<Rgb>& colours,
                 double s) {
  const double m = kLegendMargin * s;
  // Like matplotlib's "best": the place, and the shape (more columns are
  // shorter), that hides the least data. Upper right is preferred on ties:
  // fronts move towards (1, 1) and nothing lies beyond a front; the lower
  // left (the dominated region) next. Then the edges' middles.
  LegendLayout l;
  double bx = 0, by = 0;
  int best_cover = -1;
  for (int columns = 1; columns <= 3; ++columns) {
    const LegendLayout c = legend_layout(cr, f, a, s, columns);
    if (c.entries.empty()) return;
    if (columns > 1 && (c.columns < columns || c.width > a.right - a.left - 2 * m)) break;
    const double left = a.left + m, right = a.right - m - c.width;
    const double top = a.top + m, bottom = a.bottom - m - c.height;
    const double mid_x = (a.left + a.right - c.width) / 2,
                 mid_y = (a.top + a.bottom - c.height) / 2;
    const double xs[8] = {right, left, left, right, mid_x, right, mid_x, left};
    const double ys[8] = {top, bottom, top, bottom, top, mid_y, bottom, mid_y};
    for (int k = 0; k < 8; ++k) {
      const int cover = legend_cover(f, a, xs[k], ys[k], c.width, c.height, s);
      if (best_cover < 0 || cover < best_cover) {
        best_cover = cover;
        l = c;
        bx = xs[k];
        by = ys[k];
      }
    }
  }
  const double lw = std::max(1.0, std::round(s));
  const double x = crisp(bx, lw), y = crisp(by, lw);
  cairo_new_path(cr);
  cairo_rectangle(cr, x, y, std::round(l.width), std::round(l.height));
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(cr, lw);
  cairo_stroke(cr);

  set_font(cr, kLegendFont * s);
  const double dh = digit_height(cr);
  double cx = x + kLegendPad * s;
  for (int c = 0; c < l.columns; ++c) {
    for (int r = 0; r < l.rows; ++r) {
      const int k = c * l.rows + r;
      if (k >= static_cast<int>(l.entries.size())) break;
      const int i = l.entries[k];
      const double yc = y + kLegendPad * s + (r + 0.5) * l.row_height;
      draw_swatch(cr, f.series[i], i, colours[i], cx, yc, s);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      show_text_at(cr, f.series[i].label, cx + (kLegendSwatch + kLegendGap) * s, yc + dh / 2);
    }
    cx += l.column_width[c] + kLegendColumnGap * s;
  }
}

// Faint grid: reading a member's objectives off the figure is the point.
void draw_grid(cairo_t* cr, const Figure& f, const PlotArea& a, const Ticks& xt, const Ticks& yt,
               double lw) {
  cairo_new_path(cr);
  for (double v : xt.values) {
    const double x = crisp(a.x_px(f, v), lw);
    cairo_move_to(cr, x, a.top);
    cairo_line_to(cr, x, a.bottom);
  }
  for (double v : yt.values) {
    const double y = crisp(a.y_px(f, v), lw);
    cairo_move_to(cr, a.left, y);
    cairo_line_to(cr, a.right, y);
  }
  cairo_set_source_rgb(cr, 0.91, 0.91, 0.91);
  cairo_set_line_width(cr, lw);
  cairo_stroke(cr);
}

// Each series' own colour, or the palette's by its index.
std::vector<Rgb> series_colours(const Figure& f) {
  std::vector<Rgb> colours;
  for (int i = 0; i < static_cast<int>(f.series.size()); ++i)
    colours.push_back(f.series[i].colour.value_or(palette_colour(i)));
  return colours;
}

// Every series, clipped to the frame.
void draw_data(cairo_t* cr, const Figure& f, const PlotArea& a, const std::vector<Rgb>& colours,
               double s) {
  cairo_save(cr);
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_clip(cr);
  for (int i = 0; i < static_cast<int>(f.series.size()); ++i)
    draw_series(cr, f, a, f.series[i], i, colours[i], s);
  cairo_restore(cr);
}

// The axes' frame and the ticks pointing out of it.
void draw_frame(cairo_t* cr, const Figure& f, const PlotArea& a, const Ticks& xt, const Ticks& yt,
                double lw, double tick) {
  const Rgb ink{0.1, 0.1, 0.1};
  cairo_new_path(cr);
  cairo_rectangle(cr, crisp(a.left, lw), crisp(a.top, lw), std::round(a.right - a.left),
                  std::round(a.bottom - a.top));
  for (double v : xt.values) {
    const double x = crisp(a.x_px(f, v), lw);
    cairo_move_to(cr, x, crisp(a.bottom, lw));
    cairo_line_to(cr, x, crisp(a.bottom, lw) + tick);
  }
  for (double v : yt.values) {
    const double y = crisp(a.y_px(f, v), lw);
    cairo_move_to(cr, crisp(a.left, lw), y);
    cairo_line_to(cr, crisp(a.left, lw) - tick, y);
  }
  set_colour(cr, ink);
  cairo_set_line_width(cr, lw);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_stroke(cr);
}

// Where the tick labels end, for the axis labels beyond them.
struct TickLabelExtent {
  double digit_height = 0;  // of the x labels, below the ticks
  double widest_y = 0;      // the widest y label, left of the ticks
};

TickLabelExtent draw_tick_labels(cairo_t* cr, const Figure& f, const PlotArea& a, const Ticks& xt,
                                 const Ticks& yt, double tick, double s) {
  set_font(cr, kTickFont * s);
  TickLabelExtent e;
  e.digit_height = digit_height(cr);
  const double gap = kTickGap * s;
  for (double v : xt.values) {
    const std::string t = tick_label(v, xt.decimals);
    show_text_at(cr, t, a.x_px(f, v) - text_width(cr, t) / 2,
                 a.bottom + tick + gap + e.digit_height);
  }
  for (double v : yt.values) {
    const std::string t = tick_label(v, yt.decimals);
    const double w = text_width(cr, t);
    e.widest_y = std::max(e.widest_y, w);
    show_text_at(cr, t, a.left - tick - gap - w, a.y_px(f, v) + e.digit_height / 2);
  }
  return e;
}

void draw_axis_labels(cairo_t* cr, const Figure& f, const PlotArea& a, const TickLabelExtent& e,
                      double tick, double s) {
  const double gap = kTickGap * s;
  set_font(cr, kLabelFont * s);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  if (!f.x_label.empty()) {
    const double baseline = a.bottom + tick + gap + e.digit_height + kLabelGap * s + fe.ascent;
    show_text_at(cr, f.x_label, (a.left + a.right) / 2 - text_width(cr, f.x_label) / 2, baseline);
  }
  if (!f.y_label.empty()) {
    // Turned a quarter left, the glyphs' ascent points left of the baseline
    // and their descent right: keep the ascent inside the image and the
    // descent clear of the tick labels.
    const double baseline =
        std::max(fe.ascent, a.left - tick - gap - e.widest_y - kLabelGap * s - fe.descent);
    cairo_save(cr);
    cairo_translate(cr, baseline, (a.top + a.bottom) / 2);
    cairo_rotate(cr, -kPi / 2);
    show_text_at(cr, f.y_label, -text_width(cr, f.y_label) / 2, 0);
    cairo_restore(cr);
  }
}

void draw_title(cairo_t* cr, const Figure& f, const PlotArea& a, double s) {
  if (f.title.empty()) return;
  set_font(cr, kTitleFont * s);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  show_text_at(cr, f.title, (a.left + a.right) / 2 - text_width(cr, f.title) / 2,
               a.top - kLabelGap * s - fe.descent);
}

void draw_figure(cairo_t* cr, const Figure& f, int width, int height) {
  const double s = scale_of(width, height);
  const PlotArea a = plot_area(width, height);
  const double lw = std::max(1.0, std::round(s));
  const double tick = kTickLength * s;
  const Ticks xt = nice_ticks(f.x_min, f.x_max), yt = nice_ticks(f.y_min, f.y_max);
  const std::vector<Rgb> colours = series_colours(f);

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_grid(cr, f, a, xt, yt, lw);
  draw_data(cr, f, a, colours, s);
  draw_frame(cr, f, a, xt, yt, lw, tick);
  draw_axis_labels(cr, f, a, draw_tick_labels(cr, f, a, xt, yt, tick, s), tick, s);
  draw_title(cr, f, a, s);
  draw_legend(cr, f, a, colours, s);
}

void check_figure(const Figure& f, int width, int height) {
  if (width < kMinSide || height < kMinSide || width > kMaxSide || height > kMaxSide)
    throw std::invalid_argument("figure: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside " + std::to_string(kMinSide) +
                                ".." + std::to_string(kMaxSide));
  if (!(std::isfinite(f.x_min) && std::isfinite(f.x_max) && f.x_min < f.x_max &&
        std::isfinite(f.y_min) && std::isfinite(f.y_max) && f.y_min < f.y_max))
    throw std::invalid_argument("figure: each axis needs finite min < max");
  for (const Series& series : f.series)
    if (series.style == Series::kErrorBars && series.errors.size() != series.points.size())
      throw std::invalid_argument("figure: series '" + series.label + "' has " +
                                  std::to_string(series.errors.size()) + " error bars for " +
                                  std::to_string(series.points.size()) + " points");
}

}  // namespace

Rgb palette_colour(int index) {
  // Okabe-Ito without its black (kept for combined fronts) and with its
  // yellow last: yellow on white is the one pair hard to see.
  static constexpr std::uint32_t kPalette[] = {0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7,
                                               0xE69F00, 0x56B4E9, 0xF0E442};
  constexpr int n = sizeof kPalette / sizeof kPalette[0];
  return rgb_from_hex(kPalette[((index % n) + n) % n]);
}

Rgb sequential_colour(double t) {
  static constexpr std::uint32_t kViridis[] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                               0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};
  constexpr int n = sizeof kViridis / sizeof kViridis[0];
  if (!(t > 0)) t = 0;
  if (t > 1) t = 1;
  const double u = t * (n - 1);
  const int k = std::min(n - 2, static_cast<int>(u));
  const double w = u - k;
  const Rgb a = rgb_from_hex(kViridis[k]), b = rgb_from_hex(kViridis[k + 1]);
  return {a.r + (b.r - a.r) * w, a.g + (b.g - a.g) * w, a.b + (b.b - a.b) * w};
}

double PlotArea::x_px(const Figure& f, double x) const {
  return left + inset + (x - f.x_min) / (f.x_max - f.x_min) * (right - left - 2 * inset);
}

double PlotArea::y_px(const Figure& f, double y) const {
  return bottom - inset - (y - f.y_min) / (f.y_max - f.y_min) * (bottom - top - 2 * inset);
}

PlotArea plot_area(int width, int height) {
  const double s = scale_of(width, height);
  PlotArea a;
  // Whole pixels: the frame's lines then land exactly on pixel rows.
  a.left = std::round(kMarginLeft * s);
  a.right = std::round(width - kMarginRight * s);
  a.top = std::round(kMarginTop * s);
  a.bottom = std::round(height - kMarginBottom * s);
  a.inset = std::round(kInset * s);
  return a;
}

std::optional<FigureFormat> figure_format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".svg") return FigureFormat::kSvg;
  if (ext == ".png") return FigureFormat::kPng;
  return std::nullopt;
}

void write_figure(const Figure& figure, const std::string& path, FigureFormat format, int width,
                  int height) {
  check_figure(figure, width, height);
  write_file_atomically(
      path, render_with_cairo(format, width, height, figure.title, path,
                              [&](cairo_t* cr) { draw_figure(cr, figure, width, height); }));
}

}  // namespace micro3d::report
