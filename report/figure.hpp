#pragma once
// Publication-style scatter and line plots of two objectives (the paper's
// Pareto-front figures), drawn with cairo to SVG or PNG.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/colour.hpp"

namespace micro3d::report {

// Okabe-Ito colours, cycling; used for series whose colour is unset.
Rgb palette_colour(int index);
// A point of viridis, t in [0, 1]: ordered series (generations) read as a
// gradient that stays distinct for colour-blind readers and in greyscale.
Rgb sequential_colour(double t);

struct Series {
  enum Style { kPoints, kLine, kPointsAndLine, kErrorBars };
  std::string label;
  std::vector<std::pair<double, double>> points;
  Style style = kPoints;
  std::optional<Rgb> colour;  // unset: the next colour of the colour-blind-safe palette
  std::vector<std::pair<double, double>> errors;  // kErrorBars: half-widths (x, y) per point
};

struct Figure {
  std::string title, x_label = "damage done", y_label = "survival";
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  std::vector<Series> series;
};

// The axes frame in pixels (y grows downwards) for an image of width x
// height. Data [x_min, x_max] x [y_min, y_max] fills the frame less `inset`
// on each side, so markers on the range's edges are drawn whole.
struct PlotArea {
  double left = 0, top = 0, right = 0, bottom = 0;
  double inset = 0;
  double x_px(const Figure& f, double x) const;
  double y_px(const Figure& f, double y) const;
};
PlotArea plot_area(int width, int height);

enum class FigureFormat { kSvg, kPng };
// The format a path's extension names (.svg or .png, any case), if any.
std::optional<FigureFormat> figure_format_of(const std::string& path);

// Writes `figure` to `path` as SVG or PNG. The file appears complete or not
// at all; a failed write throws IoError naming `path`, a figure that cannot
// be drawn (size, ranges, series) std::invalid_argument. Points outside the
// axes' ranges are not drawn; lines are clipped to the frame.
void write_figure(const Figure& figure, const std::string& path, FigureFormat format,
                  int width = 800, int height = 600);

}  // namespace micro3d::report
