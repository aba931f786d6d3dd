#include "sim/influence_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace micro3d {
namespace {

using Cell = std::array<int, 3>;

bool overlap(const Cell& alo, const Cell& ahi, const Cell& blo, const Cell& bhi) {
  for (int a = 0; a < 3; ++a)
    if (ahi[a] < blo[a] || bhi[a] < alo[a]) return false;
  return true;
}

// In-place running sums of `rows` consecutive rows of `len` values. Four rows
// advance together so that four independent addition chains overlap.
template <typename T>
void running_sums_along_rows(T* a, std::size_t rows, std::size_t len) {
  std::size_t r = 0;
  for (; r + 4 <= rows; r += 4) {
    T* __restrict a0 = a + r * len;
    T* __restrict a1 = a0 + len;
    T* __restrict a2 = a1 + len;
    T* __restrict a3 = a2 + len;
    // Running sums in registers: a read-modify-write of a[x - 1] would wait
    // on a store-to-load forward at every element.
    T s0 = a0[0], s1 = a1[0], s2 = a2[0], s3 = a3[0];
    for (std::size_t x = 1; x < len; ++x) {
      s0 += a0[x], s1 += a1[x], s2 += a2[x], s3 += a3[x];
      a0[x] = s0, a1[x] = s1, a2[x] = s2, a3[x] = s3;
    }
  }
  for (; r < rows; ++r) {
    T* __restrict a0 = a + r * len;
    T s0 = a0[0];
    for (std::size_t x = 1; x < len; ++x) a0[x] = s0 += a0[x];
  }
}

// 3D prefix sums over a box of dim d (x fastest), in place.
template <typename T>
void prefix_sums(T* a, const Cell& d) {
  const std::size_t row = d[0], slab = static_cast<std::size_t>(d[0]) * d[1];
  running_sums_along_rows(a, static_cast<std::size_t>(d[1]) * d[2], row);
  for (std::size_t z = 0; z < static_cast<std::size_t>(d[2]); ++z) {
    for (std::size_t y = 1; y < static_cast<std::size_t>(d[1]); ++y) {
      T* __restrict r = a + z * slab + y * row;
      for (std::size_t x = 0; x < row; ++x) r[x] += r[x - row];
    }
  }
  for (std::size_t z = 1; z < static_cast<std::size_t>(d[2]); ++z) {
    T* __restrict s = a + z * slab;
    for (std::size_t x = 0; x < slab; ++x) s[x] += s[x - slab];
  }
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

InfluenceMap::InfluenceMap(const WorldSpec& world)
    : origin_(world.min), cell_size_(world.im_cell_size) {
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(std::ceil((world.max[a] - world.min[a]) / cell_size_)));
  }
}

Cell InfluenceMap::cell_of(const Eigen::Vector3d& p) const {
  Cell c{};
  for (int a = 0; a < 3; ++a) {
    const int i = static_cast<int>(std::floor((p[a] - origin_[a]) / cell_size_));
    c[a] = std::clamp(i, 0, dims_[a] - 1);
  }
  return c;
}

int InfluenceMap::linear_index(const Cell& c) const {
  return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
}

Eigen::Vector3d InfluenceMap::cell_center(int linear) const {
  const int ix = linear % dims_[0];
  const int iy = (linear / dims_[0]) % dims_[1];
  const int iz = linear / (dims_[0] * dims_[1]);
  return origin_ + cell_size_ * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5);
}

long InfluenceMap::stored_index(const Cell& c) const {
  for (const Box& b : boxes_) {
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && c[a] >= b.lo[a] && c[a] <= b.hi[a];
    if (!inside) continue;
    const Cell d = b.dim();
    return static_cast<long>(b.offset) +
           ((static_cast<long>(c[2] - b.lo[2]) * d[1] + (c[1] - b.lo[1])) * d[0] +
            (c[0] - b.lo[0]));
  }
  return -1;
}

template <typename W>
W InfluenceMap::unpack(W word) {
  return word - (((word + kHalfCountUnit) >> kCountShift) << kCountShift);
}

std::int64_t InfluenceMap::unpack_value(std::int64_t word) {
  return unpack(word);
}

std::int64_t InfluenceMap::value_at(std::size_t i) const {
  return packed_ ? unpack_value(value_[i]) : value_[i];
}

bool InfluenceMap::covered_at(std::size_t i) const {
  return packed_ ? value_[i] >= kHalfCountUnit : count_[i] > 0;
}

double InfluenceMap::value(const Cell& c) const {
  const long i = stored_index(c);
  return i < 0 ? 0.0 : static_cast<double>(value_at(i)) * kResolution;
}

bool InfluenceMap::covered(const Cell& c) const {
  const long i = stored_index(c);
  return i >= 0 && covered_at(i);
}

void InfluenceMap::group_sources(int r) {
  // Sources whose cubes overlap must share a box; boxes that grow into each
  // other merge too, until the boxes are disjoint.
  const int n = static_cast<int>(cell_.size());
  group_.resize(n);
  for (int i = 0; i < n; ++i) group_[i] = i;
  std::vector<Cell>& lo = box_lo_scratch_;
  std::vector<Cell>& hi = box_hi_scratch_;
  lo.resize(n), hi.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      lo[i][a] = std::max(0, cell_[i][a] - r);
      hi[i][a] = std::min(dims_[a] - 1, cell_[i][a] + r);
    }
  }
  // The roots still standing, ascending: a pass compares root pairs only,
  // in the order the merges have always been made (so the same boxes).
  std::vector<int>& roots = roots_scratch_;
  roots.resize(n);
  for (int i = 0; i < n; ++i) roots[i] = i;
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t a = 0; a < roots.size(); ++a) {
      const int i = roots[a];
      if (i < 0) continue;
      for (std::size_t b = a + 1; b < roots.size(); ++b) {
        const int j = roots[b];
        if (j < 0 || !overlap(lo[i], hi[i], lo[j], hi[j])) continue;
        group_[j] = i;
        for (int x = 0; x < 3; ++x)
          lo[i][x] = std::min(lo[i][x], lo[j][x]), hi[i][x] = std::max(hi[i][x], hi[j][x]);
        roots[b] = -1;
        merged = true;
      }
    }
    roots.erase(std::remove(roots.begin(), roots.end(), -1), roots.end());
  }
  // Boxes in root order, each with its sources ascending (a counting sort
  // by box).
  std::vector<int>& box_of = box_of_;
  box_of.resize(n);
  for (std::size_t k = 0; k < roots.size(); ++k) box_of[roots[k]] = static_cast<int>(k);
  boxes_.assign(roots.size(), Box{});
  for (int i = 0; i < n; ++i) {
    box_of[i] = box_of[find_root(group_, i)];
    ++boxes_[box_of[i]].count;
  }
  order_.resize(n);
  std::size_t offset = 0;
  int first = 0;
  for (std::size_t k = 0; k < roots.size(); ++k) {
    Box& b = boxes_[k];
    b.lo = lo[roots[k]], b.hi = hi[roots[k]];
    b.first = first;
    first += b.count;
    b.count = 0;  // refilled below
    b.offset = offset;
    const Cell d = b.dim();
    // Boxes start on a chunk of kChunk words (lowest_cell scans by chunks);
    // the gap stays 0, which no source covers.
    offset += static_cast<std::size_t>(d[0]) * d[1] * d[2];
    offset = (offset + kChunk - 1) / kChunk * kChunk;
  }
  for (int i = 0; i < n; ++i) {
    Box& b = boxes_[box_of[i]];
    order_[b.first + b.count++] = i;
  }
  value_.assign(offset, 0);  // capacity is kept: no allocation once warmed up
  count_.assign(packed_ ? 0 : offset, 0);
}

void InfluenceMap::fill_by_cells(const Box& box, int r) {
  // Along a row (fixed y, z) the Chebyshev distance is max(|dx|, m) with
  // m = max(|dy|, |dz|): each row of a cube is one of r + 1 patterns.
  const int span = 2 * r + 1;
  pattern_.resize(static_cast<std::size_t>(r + 1) * span);
  const Cell d = box.dim();
  for (int k = box.first; k < box.first + box.count; ++k) {
    const int s = order_[k];
    const Cell& c = cell_[s];
    const std::int64_t unit = packed_ ? kCountUnit : 0;
    for (int m = 0; m <= r; ++m)
      for (int x = -r; x <= r; ++x)
        pattern_[m * span + x + r] = start_[s] - std::max(std::abs(x), m) * decrease_[s] + unit;
    const int x0 = std::max(box.lo[0], c[0] - r), x1 = std::min(box.hi[0], c[0] + r);
    const int y0 = std::max(box.lo[1], c[1] - r), y1 = std::min(box.hi[1], c[1] + r);
    const int z0 = std::max(box.lo[2], c[2] - r), z1 = std::min(box.hi[2], c[2] + r);
    const int len = x1 - x0 + 1;
    for (int iz = z0; iz <= z1; ++iz) {
      for (int iy = y0; iy <= y1; ++iy) {
        const int m = std::max(std::abs(iy - c[1]), std::abs(iz - c[2]));
        const std::size_t row =
            box.offset +
            (static_cast<std::size_t>(iz - box.lo[2]) * d[1] + (iy - box.lo[1])) * d[0] +
            (x0 - box.lo[0]);
        const std::int64_t* __restrict p = &pattern_[m * span + (x0 - c[0] + r)];
        std::int64_t* __restrict v = &value_[row];
        for (int x = 0; x < len; ++x) v[x] += p[x];
        if (packed_) continue;
        std::int32_t* __restrict n = &count_[row];
        for (int x = 0; x < len; ++x) n[x] += 1;
      }
    }
  }
}

void InfluenceMap::fill_by_prefix_sums(const Box& box, int r) {
  // f(d) = I_s - d I_d for d <= r is sum_k w_k [d <= k] with w_k = I_d for
  // k < r and w_r = I_s - r I_d: r + 1 cube indicators per source, each 8
  // signed corners of a difference array whose prefix sums give the values.
  const Cell d = box.dim();
  auto corner = [&](int x, int y, int z) {
    return box.offset + (static_cast<std::size_t>(z - box.lo[2]) * d[1] + (y - box.lo[1])) * d[0] +
           (x - box.lo[0]);
  };
  auto add_cube = [&](const Cell& c, int k, std::int64_t w, std::int32_t n) {
    const int x0 = std::max(box.lo[0], c[0] - k), x1 = std::min(box.hi[0], c[0] + k) + 1;
    const int y0 = std::max(box.lo[1], c[1] - k), y1 = std::min(box.hi[1], c[1] + k) + 1;
    const int z0 = std::max(box.lo[2], c[2] - k), z1 = std::min(box.hi[2], c[2] + k) + 1;
    const std::size_t i000 = corner(x0, y0, z0), i100 = corner(x1, y0, z0);
    const std::size_t i010 = corner(x0, y1, z0), i110 = corner(x1, y1, z0);
    const std::size_t i001 = corner(x0, y0, z1), i101 = corner(x1, y0, z1);
    const std::size_t i011 = corner(x0, y1, z1), i111 = corner(x1, y1, z1);
    value_[i000] += w, value_[i110] += w, value_[i101] += w, value_[i011] += w;
    value_[i100] -= w, value_[i010] -= w, value_[i001] -= w, value_[i111] -= w;
    if (n == 0) return;
    count_[i000] += n, count_[i110] += n, count_[i101] += n, count_[i011] += n;
    count_[i100] -= n, count_[i010] -= n, count_[i001] -= n, count_[i111] -= n;
  };
  for (int k = box.first; k < box.first + box.count; ++k) {
    const int s = order_[k];
    for (int j = 0; j < r; ++j) add_cube(cell_[s], j, decrease_[s], 0);
    if (packed_) {
      add_cube(cell_[s], r, start_[s] - r * decrease_[s] + kCountUnit, 0);
    } else {
      add_cube(cell_[s], r, start_[s] - r * decrease_[s], 1);
    }
  }
  // Prefix sums along x, then y, then z (exact integer arithmetic).
  prefix_sums(&value_[box.offset], d);
  if (!packed_) prefix_sums(&count_[box.offset], d);
}

void InfluenceMap::build(const std::vector<InfluenceSource>& sources,
                         const InfluenceMapParams& params) {
  const int r = std::max(0, params.radius);
  radius_ = r;
  const std::size_t n = sources.size();
  cell_.resize(n), start_.resize(n), decrease_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const InfluenceSource& s = sources[i];
    const double start = params.w_health * s.health_fraction +
                         params.w_cooldown * s.cooldown_fraction + params.w_const;
    cell_[i] = cell_of(s.position);
    start_[i] = std::llround(start / kResolution);
    decrease_[i] = std::llround(start * params.falloff / kResolution);
  }
  // Counts ride in the high bits of the value words when no cell's value can
  // reach 2^52 in magnitude: one array and one set of prefix sums instead of
  // two. Otherwise a separate count array. The integers are the same.
  std::int64_t bound = 0;
  bool fits = n < 1024;
  for (std::size_t i = 0; i < n && fits; ++i) {
    bound += std::max(std::llabs(start_[i]), std::llabs(start_[i] - r * decrease_[i]));
    fits = bound < kHalfCountUnit;
  }
  packed_ = fits;
  group_sources(r);
  for (const Box& box : boxes_) {
    // Both fills give identical integers; pick the cheaper by counting cells
    // written (the prefix sums pass over the box six times).
    const Cell d = box.dim();
    const double box_cells = static_cast<double>(d[0]) * d[1] * d[2];
    const double cube =
        static_cast<double>(2 * r + 1) * (2 * r + 1) * std::min(2 * r + 1, dims_[2]);
    const bool by_cells = fill_policy_ == FillPolicy::kCells ||
                          (fill_policy_ == FillPolicy::kCheaper &&
                           box.count * cube * kCellCost <= box_cells * kPrefixCost);
    if (by_cells) {
      fill_by_cells(box, r);
    } else {
      fill_by_prefix_sums(box, r);
    }
  }
}

namespace {

// Eight stored words at a time (one AVX-512 register, or two AVX ones).
constexpr int kWordsPerStep = 8;
using Words =
    std::int64_t __attribute__((vector_size(kWordsPerStep * sizeof(std::int64_t)), aligned(8)));

}  // namespace

std::int64_t InfluenceMap::chunk_lowest(std::size_t chunk) const {
  // The lowest covered value of the chunk's words, or kNone.
  const std::size_t i = chunk * kChunk;
  std::int64_t m = kNone;
  if (packed_) {
    const Words none = Words{} + kNone;
    Words lowest = none;
    for (int k = 0; k < kChunk; k += kWordsPerStep) {
      const Words w = *reinterpret_cast<const Words*>(&value_[i + k]);
      const Words v = unpack(w);
      const Words x = w >= kHalfCountUnit ? v : none;
      lowest = x < lowest ? x : lowest;
    }
    for (int k = 0; k < kWordsPerStep; ++k) m = lowest[k] < m ? lowest[k] : m;
    return m;
  }
  for (int k = 0; k < kChunk; ++k) {
    const std::int64_t x = count_[i + k] > 0 ? value_[i + k] : kNone;
    m = x < m ? x : m;
  }
  return m;
}

std::uint64_t InfluenceMap::chunk_holding(std::size_t chunk, std::int64_t value) const {
  // Bit k: word k of the chunk is covered and holds `value`.
  static_assert(kChunk == 64, "one bit a word of a chunk");
  const std::size_t i = chunk * kChunk;
  std::uint64_t bits = 0;
  if (packed_) {
    for (int k = 0; k < kChunk; k += kWordsPerStep) {
      const Words w = *reinterpret_cast<const Words*>(&value_[i + k]);
      const Words v = unpack(w);
      const Words hit = (w >= kHalfCountUnit) & (v == value);
      for (int l = 0; l < kWordsPerStep; ++l)
        bits |= static_cast<std::uint64_t>(hit[l] != 0) << (k + l);
    }
    return bits;
  }
  for (int k = 0; k < kChunk; ++k)
    bits |= static_cast<std::uint64_t>(count_[i + k] > 0 && value_[i + k] == value) << k;
  return bits;
}

int InfluenceMap::lowest_cell(const Eigen::Vector3d& centroid) const {
  // Pass 1: the lowest value over covered cells, chunk by chunk over the
  // stored words (the extra slabs and the gaps between boxes are never
  // covered); remember each chunk's lowest.
  const std::size_t chunks = value_.size() / kChunk;
  chunk_lowest_.resize(chunks);
  std::int64_t lowest = kNone;
  for (std::size_t c = 0; c < chunks; ++c) {
    chunk_lowest_[c] = chunk_lowest(c);
    lowest = std::min(lowest, chunk_lowest_[c]);
  }
  if (lowest == kNone) return -1;
  // Pass 2: in the chunks holding it, the cell nearest the centroid, then
  // the lowest linear index (so the scan order does not matter). Squared
  // offsets per axis, only for the few cells that hold the lowest value.
  auto axis_d2 = [&](int a, int i) {
    const double off = origin_[a] + cell_size_ * (i + 0.5) - centroid[a];
    return off * off;
  };
  int best = -1;
  double best_d2 = 0;
  for (const Box& b : boxes_) {
    const Cell d = b.dim();
    const std::size_t size = static_cast<std::size_t>(d[0]) * d[1] * d[2];
    // The rims of sources' cubes often share the lowest value, so many cells
    // are candidates: their axis offsets come from a table of the box's
    // (the same expression, so the same bits), and their coordinates are
    // carried from the chunk's first word rather than divided out per cell.
    for (int a = 0; a < 3; ++a) {
      axis_d2_[a].resize(d[a]);
      for (int i = 0; i < d[a]; ++i) axis_d2_[a][i] = axis_d2(a, b.lo[a] + i);
    }
    const double min_x_d2 = *std::min_element(axis_d2_[0].begin(), axis_d2_[0].end());
    for (std::size_t c = b.offset / kChunk; c * kChunk < b.offset + size; ++c) {
      if (chunk_lowest_[c] != lowest) continue;
      const std::size_t first = c * kChunk - b.offset;  // boxes start on a chunk
      const int x0 = static_cast<int>(first % d[0]);
      const int y0 = static_cast<int>(first / d[0] % d[1]);
      const int z0 = static_cast<int>(first / (static_cast<std::size_t>(d[0]) * d[1]));
      // A chunk none of whose cells can come nearer than the best so far is
      // skipped: every cell's d2 = x + (y + z) is at least the least x plus
      // the least (y + z) of the chunk's rows, the same sums, and rounding is
      // monotone, so the bound holds for the computed values. Only a
      // strictly farther bound skips: a tie may still win on its index.
      if (best >= 0) {
        double min_yz = std::numeric_limits<double>::infinity();
        int y = y0, z = z0;
        for (int row = 0; row <= (x0 + kChunk - 1) / d[0] && z < d[2]; ++row) {
          min_yz = std::min(min_yz, axis_d2_[1][y] + axis_d2_[2][z]);
          if (++y == d[1]) y = 0, ++z;
        }
        if (min_x_d2 + min_yz > best_d2) continue;
      }
      // The chunk's cells that hold the lowest value, as bits.
      for (std::uint64_t bits = chunk_holding(c, lowest); bits != 0; bits &= bits - 1) {
        const int k = std::countr_zero(bits);
        if (first + static_cast<std::size_t>(k) >= size) break;
        int ix = x0 + k, iy = y0, iz = z0;
        while (ix >= d[0]) {
          ix -= d[0];
          if (++iy == d[1]) iy = 0, ++iz;
        }
        const double d2 = axis_d2_[0][ix] + (axis_d2_[1][iy] + axis_d2_[2][iz]);
        const int linear = linear_index({b.lo[0] + ix, b.lo[1] + iy, b.lo[2] + iz});
        if (best < 0 || d2 < best_d2 || (d2 == best_d2 && linear < best))
          best = linear, best_d2 = d2;
      }
    }
  }
  return best;
}

int InfluenceMap::lowest_cell_in_source_order() const {
  // Every cell of a source's cube lies in the source's box (group_sources).
  const int r = radius_;
  std::int64_t lowest = kNone;
  int best = -1;
  for (std::size_t s = 0; s < cell_.size(); ++s) {
    const Box& b = boxes_[box_of_[s]];
    const Cell d = b.dim();
    const Cell& c = cell_[s];
    const int x0 = std::max(0, c[0] - r), x1 = std::min(dims_[0] - 1, c[0] + r);
    const int y0 = std::max(0, c[1] - r), y1 = std::min(dims_[1] - 1, c[1] + r);
    const int z0 = std::max(0, c[2] - r), z1 = std::min(dims_[2] - 1, c[2] + r);
    // FastEcslent's loops run x, then its y (up: micro3d's z), then its z
    // (micro3d's y).
    for (int x = x0; x <= x1; ++x) {
      for (int z = z0; z <= z1; ++z) {
        for (int y = y0; y <= y1; ++y) {
          const std::size_t i =
              b.offset + (static_cast<std::size_t>(z - b.lo[2]) * d[1] + (y - b.lo[1])) * d[0] +
              (x - b.lo[0]);
          const std::int64_t v = value_at(i);
          if (v < lowest) lowest = v, best = linear_index({x, y, z});
        }
      }
    }
  }
  return best;
}

}  // namespace micro3d
