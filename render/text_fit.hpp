#pragma once
// One line of text fitted to a width with cairo's toy font API, for the HUD,
// the tile labels and the cards (render/hud.hpp): drawn at its size when it
// fits, else shrunk a little, else cut with an ellipsis, or dropped when not
// even the ellipsis fits. Malformed UTF-8 is replaced byte by byte with '?'
// first, because cairo would put the whole context (the caller's frame) into
// an error state. A shortened line lives in the TextLine itself: no
// allocation per video frame.
#include <cstddef>
#include <string>

#include <cairo.h>

namespace micro3d::render {

// Longer lines cannot fit on any frame; cutting them first bounds the work of
// fitting and the buffers below.
inline constexpr std::size_t kMaxTextBytes = 480;

// One line of text laid out: its face and size and, when the original did
// not fit, a shortened copy held in `buf`. `text` may point into the line's
// own buffers, hence no copies.
struct TextLine {
  static constexpr char kEllipsis[] = "\xE2\x80\xA6";
  char buf[kMaxTextBytes + sizeof kEllipsis];
  char clean[kMaxTextBytes + 1];  // the original with invalid UTF-8 replaced
  const char* text = "";
  double size = 0;
  bool bold = false;
  double left = 0, right = 0;  // horizontal extent from the origin, ink and advance
  double width() const { return right - left; }

  TextLine() = default;
  TextLine(const TextLine&) = delete;
  TextLine& operator=(const TextLine&) = delete;
};

// Lays out `text` (n bytes) to fit `max_w` in `font` (a cairo toy font
// family; empty: "sans-serif"): at `size` if it fits, else shrunk down to
// size * min_ratio, else cut with an ellipsis at that size. An embedded NUL
// ends the text.
void fit_text(cairo_t* cr, const std::string& font, const char* text, std::size_t n, bool bold,
              double size, double max_w, double min_ratio, TextLine& line);
void fit_text(cairo_t* cr, const std::string& font, const std::string& text, bool bold, double size,
              double max_w, double min_ratio, TextLine& line);

// Draws `line` with its extent starting at x; `baseline` is the y of the
// text's baseline.
void show_text(cairo_t* cr, const std::string& font, const TextLine& line, double x,
               double baseline);

}  // namespace micro3d::render
