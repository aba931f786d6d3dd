// GIF's palette and dither (render/gif_palette): the median cut against
// what it must keep, the dither against plain arithmetic on its output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "render/gif_palette.hpp"

namespace micro3d::render {
namespace {

std::vector<std::uint8_t> flat(int pixels, Rgb c) {
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < pixels; ++i) rgb.insert(rgb.end(), c.begin(), c.end());
  return rgb;
}

TEST(GifPalette, AFewColoursAreKeptExactly) {
  const std::vector<Rgb> colours = {
      {10, 20, 30}, {250, 120, 40}, {0, 0, 0}, {255, 255, 255}, {66, 165, 245}};
  ColourHistogram histogram;
  int n = 5000;
  for (const Rgb& c : colours) {
    const auto rgb = flat(n, c);
    histogram.add(rgb.data(), n);
    n /= 7;  // down to 2 pixels of the last colour
  }
  const std::vector<Rgb> palette = histogram.median_cut(255);
  EXPECT_EQ(std::set<Rgb>(palette.begin(), palette.end()),
            std::set<Rgb>(colours.begin(), colours.end()));
}

// A picture of many colours (a red-green gradient: 1024 of the histogram's
// bins) and 100 pixels of a far colour beside its 262 144 (0.04%, less than
// one unit's dart in one 720p frame): the cut by squared error gives them
// their own entry, where a cut by population folds them into the
// gradient's nearest box. (20 pixels are folded: 0.008% is not worth an
// entry against the gradient's own error.)
TEST(GifPalette, AFewPixelsOfADistinctColourGetTheirOwnEntry) {
  ColourHistogram histogram;
  std::vector<std::uint8_t> gradient;
  for (int r = 0; r < 256; ++r)
    for (int g = 0; g < 256; ++g)
      for (int k = 0; k < 4; ++k)
        gradient.insert(gradient.end(), {std::uint8_t(r), std::uint8_t(g), 128});
  histogram.add(gradient.data(), gradient.size() / 3);
  const auto orange = flat(100, {250, 120, 40});
  histogram.add(orange.data(), 100);
  const std::vector<Rgb> palette = histogram.median_cut(255);
  EXPECT_EQ(palette.size(), 255u);
  EXPECT_NE(std::find(palette.begin(), palette.end(), Rgb{250, 120, 40}), palette.end());
}

TEST(GifPalette, TheSameColoursGiveTheSamePalette) {
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < 20000; ++i)
    rgb.insert(rgb.end(), {std::uint8_t(i * 7), std::uint8_t(i * 13 / 5), std::uint8_t(i / 80)});
  ColourHistogram a, b;
  a.add(rgb.data(), 20000);
  b.add(rgb.data(), 20000);
  EXPECT_EQ(a.median_cut(255), b.median_cut(255));
}

TEST(GifDither, APaletteColourIsDrawnExactly) {
  FrameDitherer d({{0, 0, 0}, {66, 165, 245}, {255, 255, 255}}, 16, 8);
  const auto rgb = flat(16 * 8, {66, 165, 245});
  std::vector<std::uint8_t> indices(16 * 8);
  d.dither(rgb.data(), indices.data(), 16);
  EXPECT_TRUE(std::all_of(indices.begin(), indices.end(), [](std::uint8_t i) { return i == 1; }));
}

TEST(GifDither, AColourBetweenEntriesKeepsItsMean) {
  const int w = 64, h = 64;
  FrameDitherer d({{0, 0, 0}, {255, 255, 255}}, w, h);
  const auto rgb = flat(w * h, {100, 100, 100});
  std::vector<std::uint8_t> indices(w * h);
  d.dither(rgb.data(), indices.data(), w);
  const double white = std::count(indices.begin(), indices.end(), 1) / double(w * h);
  EXPECT_NEAR(white * 255, 100, 2.5);
}

TEST(GifDither, UnchangedPixelsKeepTheirIndexWhereOthersMove) {
  const int w = 48, h = 32;
  std::vector<Rgb> palette;
  for (int v = 0; v < 256; v += 51) palette.push_back({std::uint8_t(v), std::uint8_t(v), 128});
  FrameDitherer d(palette, w, h);
  std::vector<std::uint8_t> a;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) a.insert(a.end(), {std::uint8_t(5 * x), std::uint8_t(7 * y), 128});
  std::vector<std::uint8_t> b = a;
  for (int y = 4; y < 12; ++y)
    for (int x = 4; x < 12; ++x) b[3 * (y * w + x)] = 255;  // a block changes
  std::vector<std::uint8_t> first(w * h), second(w * h), fresh(w * h);
  d.dither(a.data(), first.data(), w);
  d.dither(b.data(), second.data(), w);
  int changed_elsewhere = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool block = y >= 4 && y < 12 && x >= 4 && x < 12;
      if (!block) changed_elsewhere += first[y * w + x] != second[y * w + x];
    }
  EXPECT_EQ(changed_elsewhere, 0);
  // Without that rule (a ditherer with no past for each frame), the change
  // shifts the error diffused after it, and pixels outside the block change.
  std::vector<std::uint8_t> plain_a(w * h);
  FrameDitherer(palette, w, h).dither(a.data(), plain_a.data(), w);
  FrameDitherer(palette, w, h).dither(b.data(), fresh.data(), w);
  int plain_changed_elsewhere = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool block = y >= 4 && y < 12 && x >= 4 && x < 12;
      if (!block) plain_changed_elsewhere += plain_a[y * w + x] != fresh[y * w + x];
    }
  EXPECT_GT(plain_changed_elsewhere, 0);
}

TEST(GifDither, NearestPrefersTheLowestIndexAmongEquals) {
  FrameDitherer d({{10, 10, 10}, {200, 200, 200}, {10, 10, 10}}, 1, 1);
  EXPECT_EQ(d.nearest({12, 12, 12}), 0);
  EXPECT_EQ(d.nearest({190, 200, 210}), 1);
}

}  // namespace
}  // namespace micro3d::render
