#pragma once
// A matrix of values drawn as coloured cells (a heat map) with a colour bar:
// the CIAO plot of a co-evolution run (report/coevolution_figures.hpp).
// Cairo, to SVG or PNG, in the style of report/figure.hpp's plots.
#include <string>
#include <vector>

#include "base/colour.hpp"
#include "report/figure.hpp"

namespace micro3d::report {

struct MatrixFigure {
  std::string title, x_label, y_label;
  std::vector<int> columns, rows;  // axis values (generations), left to right, bottom to top
  std::vector<double> values;      // rows.size() x columns.size(), row by row; NaN: no cell
  // Colours run from `low` at -limit through white at 0 to `high` at +limit.
  double limit = 1;
  Rgb low{0.835, 0.369, 0.0}, high{0.0, 0.447, 0.698};
  std::string low_label, high_label, bar_label;  // the colour bar's ends and its name
  bool diagonal = true;                          // a line where the column equals the row
};

// The colour of `value` (clamped to [-limit, limit]).
Rgb matrix_colour(const MatrixFigure& figure, double value);

// Throws std::invalid_argument for a figure that cannot be drawn (sizes,
// a limit not above 0), IoError when the file cannot be written.
void write_matrix_figure(const MatrixFigure& figure, const std::string& path, FigureFormat format,
                         int width = 800, int height = 700);

}  // namespace micro3d::report
