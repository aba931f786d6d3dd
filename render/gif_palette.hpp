#pragma once
// GIF's 256 colours for a whole clip, and each frame dithered onto them.
//
// Why by hand: Debian's libavcodec has the GIF encoder but the palette
// filters (palettegen, paletteuse) are libavfilter's, which micro3d does not
// otherwise need; the two steps are small and here they can be made to suit
// an animation, which a still-image quantiser does not:
//  - The palette is one median cut (Heckbert) over the colours of every
//    frame (a histogram at 5 bits a channel keeping each bin's exact mean),
//    so the whole clip shares one global palette and no frame's colours
//    shift against another's. The box split next is the one with the
//    largest squared error, not the most pixels, and it is cut where the
//    halves' squared error is least, not at the median, so a small patch
//    of a distinct colour (a side's units, a tracer; 0.04% of the pixels
//    in gif_palette_test) gets its own entry.
//  - Floyd-Steinberg error diffusion, serpentine, on the exact colours. Plain
//    error diffusion makes a still background shimmer from frame to frame
//    (a change anywhere shifts the error of everything after it), which
//    looks like noise and defeats GIF's inter-frame transparency. So a pixel
//    whose source colour is the same as in the previous frame keeps the
//    previous frame's index, and the error it passes on is that index's
//    real error: still regions stay still (and cost nothing in the file),
//    moving ones are dithered as usual.
// Deterministic: integer histogram, ties broken by bin order.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace micro3d::render {

using Rgb = std::array<std::uint8_t, 3>;

class ColourHistogram {
 public:
  ColourHistogram();
  // `pixels` packed R G B triples.
  void add(const std::uint8_t* rgb, std::size_t pixels);
  // At most `colours` entries (1..256), each the mean of the pixels of its
  // box; fewer when the clip has fewer distinct bins. In a fixed order
  // (the order the boxes were made), whatever the threads.
  std::vector<Rgb> median_cut(int colours) const;

 private:
  struct Bin {
    std::uint64_t count = 0;
    std::array<std::uint64_t, 3> sum{};
  };
  std::vector<Bin> bins_;  // 32768: index r5 << 10 | g5 << 5 | b5
};

// Dithers frames of one size onto one palette, remembering the last frame
// (see above). Indices are 0 .. palette.size() - 1.
class FrameDitherer {
 public:
  FrameDitherer(std::vector<Rgb> palette, int width, int height);
  // `rgb`: packed rows top down; `indices`: `stride` bytes a row.
  void dither(const std::uint8_t* rgb, std::uint8_t* indices, int stride);

  // The palette entry nearest `c` (squared RGB distance; the lowest index
  // among equals). Looked up once per 6-bit-a-channel cell and then cached.
  std::uint8_t nearest(const Rgb& c);

 private:
  std::vector<Rgb> palette_;
  int width_, height_;
  std::vector<std::int16_t> cache_;  // 2^18 cells, -1: not looked up yet
  std::vector<std::uint8_t> last_rgb_, last_indices_;
  bool have_last_ = false;
  // Diffused error of this row and the next, 16ths, three channels, with a
  // guard pixel at each end.
  std::vector<int> error_this_, error_next_;
};

}  // namespace micro3d::render
