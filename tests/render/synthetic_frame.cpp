// The sink tests' made-up frames.
#include "tests/render/synthetic_frame.hpp"

#include <cmath>

namespace micro3d::render {

Image synthetic_frame(int w, int h, int t, int padding) {
  Image image(w, h);
  image.stride = 4 * w + padding;
  image.pixels.assign(static_cast<std::size_t>(image.stride) * h, 0);
  const int side = h / 4;
  const int square_x = (16 + 8 * t) % (w - side) / 2 * 2;
  const int square_y = h / 3 / 2 * 2;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* p = image.row(y);
    for (int x = 0; x < w; ++x, p += 4) {
      const bool in_square =
          x >= square_x && x < square_x + side && y >= square_y && y < square_y + side;
      const double wave = std::sin(6.2831853 * (x + y + 6.0 * t) / w);
      p[0] = in_square ? 60 : static_cast<std::uint8_t>(128 + 90 * wave);
      p[1] = in_square ? 40 : static_cast<std::uint8_t>(255 * y / (h - 1));
      p[2] = in_square ? 230 : static_cast<std::uint8_t>(255 * x / (w - 1));
      p[3] = 255;
    }
  }
  return image;
}

std::vector<std::uint8_t> to_rgb(const Image& image) {
  std::vector<std::uint8_t> rgb;
  rgb.reserve(static_cast<std::size_t>(3) * image.width * image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* p = image.row(y);
    for (int x = 0; x < image.width; ++x, p += 4) rgb.insert(rgb.end(), {p[2], p[1], p[0]});
  }
  return rgb;
}

}  // namespace micro3d::render
