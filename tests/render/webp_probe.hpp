#pragma once
// Reads animated WebP files back, for tests. FFmpeg 5.1 cannot decode an
// animated WebP (its decoder takes single images), so the container is read
// here by its specification (RIFF: VP8X canvas, ANIM loop, one ANMF chunk
// per frame) and each frame's own image is decoded by libavcodec's WebP
// decoder, wrapped as the still WebP file it would be on its own.
#include <cstdint>
#include <string>
#include <vector>

namespace micro3d::render {

struct WebpFrame {
  int x = 0, y = 0;           // offset on the canvas
  int width = 0, height = 0;  // of this frame's rectangle
  int duration_ms = 0;
  std::string codec;                // "VP8 " (lossy) or "VP8L" (lossless)
  std::vector<std::uint8_t> image;  // the frame's image chunks (ALPH, VP8 or VP8L)
};

struct WebpAnimation {
  int canvas_width = 0, canvas_height = 0;
  bool animated = false;  // VP8X's animation flag
  int loop_count = -1;    // ANIM's; 0 is for ever
  std::vector<WebpFrame> frames;
};

// Throws std::runtime_error for a file that is not an animated WebP.
WebpAnimation read_webp_animation(const std::string& path);

// Frame `frame`'s own rectangle decoded by libavcodec to packed RGB24 (width
// and height are the rectangle's). False if libavcodec cannot decode it.
bool decode_webp_frame_rgb(const WebpFrame& frame, int& width, int& height,
                           std::vector<std::uint8_t>& rgb);

}  // namespace micro3d::render
