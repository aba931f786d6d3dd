#pragma once
// The gallery page as one self-contained HTML file: the style and the
// script inline (report/gallery_assets.hpp), the figures as inline SVG
// (report/gallery_svg.hpp), the members' details as HTML, and the little
// the script needs (each member's videos) as inline JSON. No request leaves
// the page but for the videos, by relative path, so it works from file://
// with no server and no network.
//
// Without the script every member's details are shown one after another
// and each point links to them; with it, choosing a point (click, or Tab
// and Enter) shows that member beside the plot and plays its first video.
//
// The same page gives the same bytes: nothing here reads a clock or the
// environment.
#include <string>

#include "report/gallery_page.hpp"

namespace micro3d::report {

// Throws std::invalid_argument for a figure naming a member the page does
// not have, or two members with one key.
std::string gallery_html(const GalleryPage& page);

}  // namespace micro3d::report
