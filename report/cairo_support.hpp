#pragma once
// What report/'s cairo figures share: surfaces and contexts owned by
// handles, one SVG or PNG output path, the tick rule and the text helpers.
#include <cairo.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "report/figure.hpp"

namespace micro3d::report {

inline constexpr const char* kFont = "DejaVu Sans";

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

// The bytes of a width x height SVG (in pixels, with `title` as its
// <title>) or PNG that `draw` paints. A cairo failure throws
// std::runtime_error naming `path`.
std::string render_with_cairo(FigureFormat format, int width, int height, const std::string& title,
                              const std::string& path, const std::function<void(cairo_t*)>& draw);

struct Ticks {
  std::vector<double> values;
  int decimals = 0;
};
// Steps of 1, 2 or 5 times a power of ten, about five to the range, so that
// [0, 1] gets 0, 0.2, ..., 1 as in the paper's figures.
Ticks nice_ticks(double lo, double hi);
std::string tick_label(double v, int decimals);

void set_font(cairo_t* cr, double size);
double text_width(cairo_t* cr, const std::string& text);
// Height of a digit above the baseline: centres numbers on ticks by their
// ink rather than by the font's ascent, which includes room for accents.
double digit_height(cairo_t* cr);
void show_text_at(cairo_t* cr, const std::string& text, double x, double baseline);

}  // namespace micro3d::report
