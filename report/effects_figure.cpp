#include "report/effects_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "report/cairo_support.hpp"

namespace micro3d::report {
namespace {

constexpr double kRowHeight = 22, kHeaderHeight = 96, kFooter = 16, kMargin = 12;
constexpr double kFont = 12, kTitleFont = 15;
// The palette of the CIAO figure: orange for negative, blue for positive.
constexpr Rgb kLow{0.835, 0.369, 0.0}, kHigh{0.0, 0.447, 0.698};

Rgb shade(double t) {  // t in [-1, 1]
  const Rgb end = t < 0 ? kLow : kHigh;
  const double a = std::min(1.0, std::fabs(t));
  return {1 + (end.r - 1) * a, 1 + (end.g - 1) * a, 1 + (end.b - 1) * a};
}

void draw(cairo_t* cr, const EffectsFigure& f, int width, int height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  set_font(cr, kFont);
  double label_w = 0;
  for (const std::string& r : f.rows) label_w = std::max(label_w, text_width(cr, r));
  label_w = std::min(label_w + 2 * kMargin, width * 0.45);
  const double left = label_w, right = width - kMargin;
  const double cell_w = (right - left) / f.columns.size();
  const double top = kHeaderHeight;
  const double dh = digit_height(cr);
  // Each column coloured against its own largest |effect|: responses have
  // different units (claims met, damage, front points).
  std::vector<double> scale(f.columns.size(), 0);
  for (std::size_t r = 0; r < f.rows.size(); ++r)
    for (std::size_t c = 0; c < f.columns.size(); ++c)
      scale[c] = std::max(scale[c], std::fabs(f.values[r * f.columns.size() + c]));
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    const double y = top + r * kRowHeight;
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    std::string label = f.rows[r];
    while (label.size() > 4 && text_width(cr, label) > label_w - kMargin)
      label = label.substr(0, label.size() - 4) + "...";
    show_text_at(cr, label, kMargin / 2, y + kRowHeight / 2 + dh / 2);
    for (std::size_t c = 0; c < f.columns.size(); ++c) {
      const double v = f.values[r * f.columns.size() + c];
      const double t = scale[c] > 0 ? v / scale[c] : 0;
      const Rgb col = shade(t);
      cairo_set_source_rgb(cr, col.r, col.g, col.b);
      cairo_rectangle(cr, left + c * cell_w, y, cell_w, kRowHeight);
      cairo_fill(cr);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%+.2f", v);
      // Dark cells get white text, so every value stays legible.
      if (std::fabs(t) > 0.6)
        cairo_set_source_rgb(cr, 1, 1, 1);
      else
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      show_text_at(cr, buf, left + (c + 0.5) * cell_w - text_width(cr, buf) / 2,
                   y + kRowHeight / 2 + dh / 2);
    }
  }
  // Grid and headers.
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(cr, 1);
  for (std::size_t c = 0; c <= f.columns.size(); ++c) {
    cairo_move_to(cr, left + c * cell_w, top);
    cairo_line_to(cr, left + c * cell_w, top + f.rows.size() * kRowHeight);
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  for (std::size_t c = 0; c < f.columns.size(); ++c) {
    cairo_save(cr);
    cairo_translate(cr, left + (c + 0.5) * cell_w + dh / 2, top - 4);
    cairo_rotate(cr, -0.6);
    show_text_at(cr, f.columns[c], 0, 0);
    cairo_restore(cr);
  }
  set_font(cr, kTitleFont);
  show_text_at(cr, f.title, kMargin / 2, kTitleFont + 4);
  (void)height;
}

}  // namespace

void write_effects_figure(const EffectsFigure& f, const std::string& path, FigureFormat format,
                          int width) {
  if (f.rows.empty() || f.columns.empty() || f.values.size() != f.rows.size() * f.columns.size())
    throw std::invalid_argument("effects figure: values do not fill rows x columns");
  if (width < 200 || width > 20000)
    throw std::invalid_argument("effects figure: width out of range");
  const int height = static_cast<int>(kHeaderHeight + f.rows.size() * kRowHeight + kFooter);
  write_file_atomically(path, render_with_cairo(format, width, height, f.title, path,
                                                [&](cairo_t* cr) { draw(cr, f, width, height); }));
}

}  // namespace micro3d::report
