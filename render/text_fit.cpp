#include "render/text_fit.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace micro3d::render {
namespace {

void select_face(cairo_t* cr, const std::string& font, bool bold, double size) {
  cairo_select_font_face(cr, font.empty() ? "sans-serif" : font.c_str(), CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

void measure(cairo_t* cr, TextLine& line) {
  if (line.text[0] == '\0') {
    line.left = line.right = 0;
    return;
  }
  cairo_text_extents_t e;
  cairo_text_extents(cr, line.text, &e);
  line.left = std::min(0.0, e.x_bearing);
  line.right = std::max(e.x_advance, e.x_bearing + e.width);
}

std::size_t utf8_floor(const char* s, std::size_t n) {
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return n;
}

// What cairo's own UTF-8 check accepts (cairo-unicode.c, UNICODE_VALID).
bool valid_code_point(std::uint32_t c) {
  return c < 0x110000 && (c & 0xFFFFF800) != 0xD800 && (c < 0xFDD0 || c > 0xFDEF) &&
         (c & 0xFFFE) != 0xFFFE;
}

// The length of the well-formed UTF-8 sequence at s (n > 0 bytes left), or
// 0 when it is malformed, overlong or a code point cairo rejects.
std::size_t sequence_length(const unsigned char* s, std::size_t n) {
  const unsigned char b = s[0];
  if (b < 0x80) return 1;
  std::size_t len;
  std::uint32_t c, min;
  if ((b & 0xE0) == 0xC0) {
    len = 2, c = b & 0x1F, min = 0x80;
  } else if ((b & 0xF0) == 0xE0) {
    len = 3, c = b & 0x0F, min = 0x800;
  } else if ((b & 0xF8) == 0xF0) {
    len = 4, c = b & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (len > n) return 0;
  for (std::size_t i = 1; i < len; ++i) {
    if ((s[i] & 0xC0) != 0x80) return 0;
    c = (c << 6) | (s[i] & 0x3F);
  }
  return c >= min && valid_code_point(c) ? len : 0;
}

bool valid_utf8(const char* s, std::size_t n) {
  const auto* u = reinterpret_cast<const unsigned char*>(s);
  for (std::size_t i = 0; i < n;) {
    const std::size_t len = sequence_length(u + i, n - i);
    if (len == 0) return false;
    i += len;
  }
  return true;
}

// Copies up to kMaxTextBytes of `s` into line.clean with every malformed byte
// replaced by '?', because cairo turns invalid UTF-8 into an error state of
// the whole context, which would break the caller's frame. Returns the
// length; `truncated` tells whether input was left over.
std::size_t sanitize(const char* s, std::size_t n, TextLine& line, bool& truncated) {
  const auto* u = reinterpret_cast<const unsigned char*>(s);
  std::size_t i = 0, o = 0;
  while (i < n) {
    std::size_t len = sequence_length(u + i, n - i);
    if (o + std::max<std::size_t>(len, 1) > kMaxTextBytes) break;
    if (len == 0) {
      line.clean[o++] = '?';
      ++i;
    } else {
      std::memcpy(line.clean + o, s + i, len);
      o += len;
      i += len;
    }
  }
  line.clean[o] = '\0';
  truncated = i < n;
  return o;
}

// Puts the first `n` bytes of `src` and an ellipsis into line.buf; spaces
// before the ellipsis would only push it away from the text.
void cut(const char* src, std::size_t n, TextLine& line) {
  while (n > 0 && src[n - 1] == ' ') --n;
  std::memcpy(line.buf, src, n);
  std::memcpy(line.buf + n, TextLine::kEllipsis, sizeof TextLine::kEllipsis);
  line.text = line.buf;
}

}  // namespace

void fit_text(cairo_t* cr, const std::string& font, const char* text, std::size_t n, bool bold,
              double size, double max_w, double min_ratio, TextLine& line) {
  line.bold = bold;
  line.size = size;
  // cairo takes NUL-terminated strings: an embedded NUL ends the text.
  if (const void* nul = std::memchr(text, '\0', n)) n = static_cast<const char*>(nul) - text;
  bool too_long = n > kMaxTextBytes;
  if (valid_utf8(text, std::min(n, kMaxTextBytes))) {
    if (too_long) n = utf8_floor(text, kMaxTextBytes);
  } else {
    n = sanitize(text, n, line, too_long);
    text = line.clean;
  }
  line.text = text;
  select_face(cr, font, bold, size);
  if (!too_long) {
    measure(cr, line);
    if (line.width() <= max_w) return;
    // Text width is close to proportional to size, so one step suffices.
    line.size = std::max(size * min_ratio, size * max_w / line.width());
    cairo_set_font_size(cr, line.size);
    measure(cr, line);
    if (line.width() <= max_w) return;
  } else {
    line.size = size * min_ratio;
    cairo_set_font_size(cr, line.size);
  }
  auto fits = [&](std::size_t k) {
    cut(text, k, line);
    measure(cr, line);
    return line.width() <= max_w;
  };
  if (max_w <= 0 || !fits(0)) {
    line.text = "";
    line.left = line.right = 0;
    return;
  }
  // Snapping down to a code point boundary keeps fits(utf8_floor(k))
  // monotonic in k, so a plain binary search over bytes finds the longest cut.
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo + 1) / 2;
    if (fits(utf8_floor(text, mid))) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  fits(utf8_floor(text, lo));
}

void fit_text(cairo_t* cr, const std::string& font, const std::string& text, bool bold, double size,
              double max_w, double min_ratio, TextLine& line) {
  fit_text(cr, font, text.c_str(), text.size(), bold, size, max_w, min_ratio, line);
}

void show_text(cairo_t* cr, const std::string& font, const TextLine& line, double x,
               double baseline) {
  if (line.text[0] == '\0') return;
  select_face(cr, font, line.bold, line.size);
  cairo_move_to(cr, x - line.left, baseline);
  cairo_show_text(cr, line.text);
}

}  // namespace micro3d::render
