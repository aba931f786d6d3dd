#pragma once
// Frames made up for the sink tests: a smooth gradient drifting with `t` and
// a coloured square moving across it, both motion and edges for the
// encoders; and the packed RGB a decoder should give back.
#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace micro3d::render {

// `padding` bytes end each row.
Image synthetic_frame(int w, int h, int t, int padding = 0);
std::vector<std::uint8_t> to_rgb(const Image& image);

}  // namespace micro3d::render
