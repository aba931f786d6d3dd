#pragma once
// micro3d-render paths REPLAY -o FILE.svg|.png: every unit's trajectory
// in one figure, drawn with cairo (no GL): a top view (one scale across and up)
// over a side view (x, altitude) sharing its x axis, each unit's line
// coloured by time (pale at the start, deep at the end, in its side's hue),
// a ring where it started and a cross where it died. The figure's model
// (where each panel maps the world) is apart from its drawing so the tests
// can find a unit's marks.
#include <string>

#include <Eigen/Core>

#include "render/hud.hpp"
#include "render/style.hpp"
#include "replays/replay.hpp"

namespace micro3d::render {

struct PathsFigure {
  int width = 0, height = 0;
  HudRect top, side;  // the two panels, in pixels
  // The top view's across axis is the world's longer one (x, or y when the
  // skirmish spread further along y), its up axis the other; the side view
  // shares the across axis, with altitude up.
  bool across_is_y = false;
  double a0 = 0, b0 = 0, z0 = 0;  // world coordinates at the panels' left and bottom edges
  double scale = 1, z_scale = 1;  // pixels per world unit: across and up; altitude
  Eigen::Vector2d top_at(const Eigen::Vector3d& p) const;
  Eigen::Vector2d side_at(const Eigen::Vector3d& p) const;
};

// Where `replay` is drawn in a figure of the style's paths size.
PathsFigure paths_figure(const replay::Replay& replay, const RenderStyle& style);

// A unit of `side`'s line colour at fraction `f` (0 start .. 1 end) of the skirmish.
Rgb paths_colour(const RenderStyle& style, int side, double f);

// The figure as SVG or PNG bytes (`svg`), the same bytes for the same replay.
std::string draw_paths(const replay::Replay& replay, const RenderStyle& style, bool svg);

// Reads the replay and writes the figure to `out` (.svg or .png, by its
// extension; another is bad input), whole or not at all.
void run_paths(const std::string& replay, const RenderStyle& style, const std::string& out);

}  // namespace micro3d::render
