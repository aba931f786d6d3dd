#pragma once
// A table of effects drawn as a heat map: one row per term (a factor, or an
// interaction with its aliases), one column per response, each cell coloured
// by its effect relative to the column's largest and labelled with its
// value. The figure of `micro3d sweep` (docs/SWEEP.md). Cairo, SVG or PNG.
#include <string>
#include <vector>

#include "report/figure.hpp"

namespace micro3d::report {

struct EffectsFigure {
  std::string title;
  std::vector<std::string> rows, columns;
  std::vector<double> values;  // rows x columns, row by row
};

// Throws std::invalid_argument for sizes that do not match, IoError when the
// file cannot be written. The image's height follows the number of rows.
void write_effects_figure(const EffectsFigure& figure, const std::string& path, FigureFormat format,
                          int width = 1000);

}  // namespace micro3d::report
