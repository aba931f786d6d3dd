// Median cut and temporally stable Floyd-Steinberg (design in gif_palette.hpp).
#include "render/gif_palette.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace micro3d::render {
namespace {

constexpr int kBins = 1 << 15;

int bin_of(const std::uint8_t* p) {
  return (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3);
}

}  // namespace

ColourHistogram::ColourHistogram() : bins_(kBins) {}

void ColourHistogram::add(const std::uint8_t* rgb, std::size_t pixels) {
  for (std::size_t i = 0; i < pixels; ++i, rgb += 3) {
    Bin& b = bins_[bin_of(rgb)];
    ++b.count;
    for (int c = 0; c < 3; ++c) b.sum[c] += rgb[c];
  }
}

std::vector<Rgb> ColourHistogram::median_cut(int colours) const {
  if (colours < 1 || colours > 256) throw std::invalid_argument("median_cut: 1 to 256 colours");
  // A bin's colour is the exact mean of its pixels.
  struct Entry {
    std::array<double, 3> mean;
    std::uint64_t count;
    std::array<std::uint64_t, 3> sum;
  };
  std::vector<Entry> entries;
  for (const Bin& b : bins_) {
    if (b.count == 0) continue;
    Entry e{{}, b.count, b.sum};
    for (int c = 0; c < 3; ++c) e.mean[c] = static_cast<double>(b.sum[c]) / b.count;
    entries.push_back(e);
  }
  if (entries.empty()) return {Rgb{0, 0, 0}};

  // A box: a range of `entries`, its squared error along its worst axis.
  struct Box {
    std::size_t begin, end;
    int axis = 0;
    double error = 0;
  };
  auto measure = [&](Box& box) {
    box.error = -1;
    for (int c = 0; c < 3; ++c) {
      double n = 0, s = 0, s2 = 0;
      for (std::size_t i = box.begin; i < box.end; ++i) {
        const double w = static_cast<double>(entries[i].count);
        n += w, s += w * entries[i].mean[c], s2 += w * entries[i].mean[c] * entries[i].mean[c];
      }
      const double error = s2 - s * s / n;
      if (error > box.error) box.error = error, box.axis = c;
    }
    if (box.end - box.begin < 2) box.error = -1;  // one bin: cannot split
  };
  std::vector<Box> boxes{{0, entries.size()}};
  measure(boxes[0]);
  while (static_cast<int>(boxes.size()) < colours) {
    const auto worst = std::max_element(
        boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.error < b.error; });
    if (worst->error <= 0) break;
    Box box = *worst;
    const int axis = box.axis;
    // Stable: equal means keep their bin order.
    std::stable_sort(
        entries.begin() + box.begin, entries.begin() + box.end,
        [axis](const Entry& a, const Entry& b) { return a.mean[axis] < b.mean[axis]; });
    // The cut along that axis that leaves the least squared error in the
    // two halves (prefix sums over the sorted bins): it splits a few
    // pixels of a far colour off first, where the weighted median would
    // cut through the crowd beside them.
    double n = 0, sum = 0, sum2 = 0;
    for (std::size_t i = box.begin; i < box.end; ++i) {
      const double w = static_cast<double>(entries[i].count), v = entries[i].mean[axis];
      n += w, sum += w * v, sum2 += w * v * v;
    }
    double ln = 0, ls = 0, ls2 = 0, best = -1;
    std::size_t cut = box.begin + 1;
    for (std::size_t k = box.begin + 1; k < box.end; ++k) {
      const double w = static_cast<double>(entries[k - 1].count), v = entries[k - 1].mean[axis];
      ln += w, ls += w * v, ls2 += w * v * v;
      const double rn = n - ln, rs = sum - ls, rs2 = sum2 - ls2;
      const double error = (ls2 - ls * ls / ln) + (rs2 - rs * rs / rn);
      if (best < 0 || error < best) best = error, cut = k;
    }
    Box low{box.begin, cut}, high{cut, box.end};
    measure(low);
    measure(high);
    *worst = low;
    boxes.push_back(high);
  }

  std::vector<Rgb> palette;
  for (const Box& box : boxes) {
    std::uint64_t n = 0;
    std::array<std::uint64_t, 3> s{};
    for (std::size_t i = box.begin; i < box.end; ++i) {
      n += entries[i].count;
      for (int c = 0; c < 3; ++c) s[c] += entries[i].sum[c];
    }
    Rgb colour;
    for (int c = 0; c < 3; ++c) colour[c] = static_cast<std::uint8_t>((s[c] + n / 2) / n);
    palette.push_back(colour);
  }
  return palette;
}

FrameDitherer::FrameDitherer(std::vector<Rgb> palette, int width, int height)
    : palette_(std::move(palette)),
      width_(width),
      height_(height),
      cache_(1 << 18, -1),
      last_rgb_(static_cast<std::size_t>(3) * width * height),
      last_indices_(static_cast<std::size_t>(width) * height),
      error_this_(static_cast<std::size_t>(3) * (width + 2)),
      error_next_(static_cast<std::size_t>(3) * (width + 2)) {
  if (palette_.empty() || palette_.size() > 256)
    throw std::invalid_argument("FrameDitherer: 1 to 256 colours");
}

std::uint8_t FrameDitherer::nearest(const Rgb& c) {
  const int cell = (c[0] >> 2) << 12 | (c[1] >> 2) << 6 | (c[2] >> 2);
  if (cache_[cell] >= 0) return static_cast<std::uint8_t>(cache_[cell]);
  // The cell's centre stands for all 64 colours in it.
  const int centre[3] = {(c[0] & ~3) + 2, (c[1] & ~3) + 2, (c[2] & ~3) + 2};
  int best = 0, best_distance = 1 << 30;
  for (std::size_t k = 0; k < palette_.size(); ++k) {
    int d = 0;
    for (int ch = 0; ch < 3; ++ch)
      d += (centre[ch] - palette_[k][ch]) * (centre[ch] - palette_[k][ch]);
    if (d < best_distance) best_distance = d, best = static_cast<int>(k);
  }
  cache_[cell] = static_cast<std::int16_t>(best);
  return static_cast<std::uint8_t>(best);
}

void FrameDitherer::dither(const std::uint8_t* rgb, std::uint8_t* indices, int stride) {
  std::fill(error_next_.begin(), error_next_.end(), 0);
  for (int y = 0; y < height_; ++y) {
    std::swap(error_this_, error_next_);
    std::fill(error_next_.begin(), error_next_.end(), 0);
    // Serpentine: every other row right to left, so errors do not all drift one way.
    const bool forward = y % 2 == 0;
    const int step = forward ? 1 : -1;
    for (int i = 0; i < width_; ++i) {
      const int x = forward ? i : width_ - 1 - i;
      const std::size_t p = static_cast<std::size_t>(y) * width_ + x;
      const std::uint8_t* src = rgb + 3 * p;
      int* e = &error_this_[3 * (x + 1)];
      std::uint8_t index;
      int error[3];
      if (have_last_ && std::memcmp(src, &last_rgb_[3 * p], 3) == 0) {
        index = last_indices_[p];
        for (int c = 0; c < 3; ++c) error[c] = 16 * (src[c] - palette_[index][c]);
      } else {
        Rgb want;
        for (int c = 0; c < 3; ++c)
          want[c] = static_cast<std::uint8_t>(std::clamp(src[c] + e[c] / 16, 0, 255));
        index = nearest(want);
        for (int c = 0; c < 3; ++c) error[c] = 16 * (want[c] - palette_[index][c]);
      }
      indices[static_cast<std::size_t>(y) * stride + x] = index;
      last_indices_[p] = index;
      // 7/16 ahead, 3/16 behind-below, 5/16 below, 1/16 ahead-below; the
      // guard pixels take what falls off the edges.
      int* ahead = &error_this_[3 * (x + 1 + step)];
      int* below = &error_next_[3 * (x + 1)];
      for (int c = 0; c < 3; ++c) {
        ahead[c] += error[c] * 7 / 16;
        below[3 * -step + c] += error[c] * 3 / 16;
        below[c] += error[c] * 5 / 16;
        below[3 * step + c] += error[c] / 16;
      }
    }
  }
  std::memcpy(last_rgb_.data(), rgb, last_rgb_.size());
  have_last_ = true;
}

}  // namespace micro3d::render
