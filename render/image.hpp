#pragma once
// One video frame in memory. Pixels are 8-bit B, G, R, A in that byte order
// (cairo's ARGB32 on little-endian machines, so the HUD draws straight onto
// the frame), rows top to bottom, `stride` bytes apart, alpha 255 (opaque,
// so premultiplied and straight alpha agree).
#include <cstdint>
#include <vector>

namespace micro3d::render {

struct Image {
  int width = 0;
  int height = 0;
  int stride = 0;  // bytes per row, >= 4 * width
  std::vector<std::uint8_t> pixels;

  Image() = default;
  Image(int w, int h)
      : width(w), height(h), stride(4 * w), pixels(static_cast<std::size_t>(4) * w * h) {}
  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * stride; }
  const std::uint8_t* row(int y) const {
    return pixels.data() + static_cast<std::size_t>(y) * stride;
  }
};

}  // namespace micro3d::render
