#pragma once
// The one colour type of micro3d: the renderer's scene, HUD and cards and the
// report's figures all draw with it.
#include <cstdint>

namespace micro3d {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

// 0xRRGGBB, as colours are written in palettes.
constexpr Rgb rgb_from_hex(std::uint32_t rrggbb) {
  return {((rrggbb >> 16) & 0xff) / 255.0, ((rrggbb >> 8) & 0xff) / 255.0, (rrggbb & 0xff) / 255.0};
}

// a + (b - a) * t: a colour between two, e.g. a side's colour lightened
// towards the text colour.
constexpr Rgb mix(const Rgb& a, const Rgb& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

}  // namespace micro3d
