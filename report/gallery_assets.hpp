#pragma once
// The gallery page's stylesheet and script, inlined into the page
// (report/gallery_html.hpp): kept apart from the HTML writer so that each
// reads as what it is. System fonts only, no external resource.
namespace micro3d::report {

extern const char* const kGalleryCss;
// Reads the JSON block #gallery-data: {"members": {KEY: {"videos":
// [{"src", "caption"}]}}, "first": KEY}.
extern const char* const kGalleryScript;

}  // namespace micro3d::report
