#pragma once
// A gallery figure as inline SVG, written as text by this one writer: the
// series of report/figure.hpp on the cairo figures' own geometry
// (plot_area, nice_ticks, the marker of each series), and every member of
// the figure as a numbered marker that is a link (<a href="#KEY"> with a
// <title>), so it can be clicked, tabbed to and read by a screen reader. A
// marker that would cover an earlier one is set beside it, with a leader
// line to its true point.
// The decoration (grid, series) is aria-hidden; only the links speak.
//
// Coordinates are written with one decimal: the same figure gives the same
// bytes.
#include <string>
#include <vector>

#include "report/gallery_page.hpp"

namespace micro3d::report {

// The SVG's size in user units (it scales to its box on the page).
inline constexpr int kGallerySvgWidth = 640, kGallerySvgHeight = 460;

// `members`: the figure's members, in its order (marker k + 1 is members[k]).
std::string gallery_svg(const GalleryFigure& figure,
                        const std::vector<const GalleryMember*>& members,
                        const Rgb side_colours[2]);

// A legend swatch of series `index` (its marker, its line or bar), 30 x 14.
std::string series_swatch_svg(const Series& series, int index, const Rgb& colour);

// "#rrggbb".
std::string css_colour(const Rgb& c);

}  // namespace micro3d::report
