#include "sim/influence_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace micro3d {

InfluenceMap::InfluenceMap(const WorldSpec& world)
    : origin_(world.min), cell_size_(world.im_cell_size) {
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(std::ceil((world.max[a] - world.min[a]) / cell_size_)));
  }
  lo_ = {0, 0, 0};
  hi_ = {-1, -1, -1};
}

std::array<int, 3> InfluenceMap::cell_of(const Eigen::Vector3d& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const int i = static_cast<int>(std::floor((p[a] - origin_[a]) / cell_size_));
    c[a] = std::clamp(i, 0, dims_[a] - 1);
  }
  return c;
}

int InfluenceMap::linear_index(const std::array<int, 3>& c) const {
  return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
}

Eigen::Vector3d InfluenceMap::cell_center(int linear) const {
  const int ix = linear % dims_[0];
  const int iy = (linear / dims_[0]) % dims_[1];
  const int iz = linear / (dims_[0] * dims_[1]);
  return origin_ + cell_size_ * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5);
}

int InfluenceMap::region_offset(const std::array<int, 3>& c) const {
  for (int a = 0; a < 3; ++a)
    if (c[a] < lo_[a] || c[a] > hi_[a]) return -1;
  const int wx = hi_[0] - lo_[0] + 1, wy = hi_[1] - lo_[1] + 1;
  return ((c[2] - lo_[2]) * wy + (c[1] - lo_[1])) * wx + (c[0] - lo_[0]);
}

double InfluenceMap::value(const std::array<int, 3>& c) const {
  const int o = region_offset(c);
  return o < 0 ? 0.0 : values_[o];
}

bool InfluenceMap::covered(const std::array<int, 3>& c) const {
  const int o = region_offset(c);
  return o >= 0 && coverage_[o] > 0;
}

void InfluenceMap::build(const std::vector<InfluenceSource>& sources,
                         const InfluenceMapParams& params) {
  lo_ = {0, 0, 0};
  hi_ = {-1, -1, -1};
  if (sources.empty()) return;
  const int r = params.radius;
  lo_ = dims_;
  hi_ = {-1, -1, -1};
  for (const auto& s : sources) {
    const auto c = cell_of(s.position);
    for (int a = 0; a < 3; ++a) {
      lo_[a] = std::min(lo_[a], std::max(0, c[a] - r));
      hi_[a] = std::max(hi_[a], std::min(dims_[a] - 1, c[a] + r));
    }
  }
  const int wx = hi_[0] - lo_[0] + 1, wy = hi_[1] - lo_[1] + 1, wz = hi_[2] - lo_[2] + 1;
  const std::size_t n = static_cast<std::size_t>(wx) * wy * wz;
  values_.assign(n, 0.0);  // capacity is kept: no allocation once warmed up
  coverage_.assign(n, 0);
  profile_.resize(static_cast<std::size_t>(r) + 1);

  for (const auto& s : sources) {
    const double start = params.w_health * s.health_fraction +
                         params.w_cooldown * s.cooldown_fraction + params.w_const;
    const double decrease = start * params.falloff;
    for (int d = 0; d <= r; ++d) profile_[d] = start - d * decrease;
    const auto c = cell_of(s.position);
    const int x0 = std::max(lo_[0], c[0] - r), x1 = std::min(hi_[0], c[0] + r);
    const int y0 = std::max(lo_[1], c[1] - r), y1 = std::min(hi_[1], c[1] + r);
    const int z0 = std::max(lo_[2], c[2] - r), z1 = std::min(hi_[2], c[2] + r);
    for (int iz = z0; iz <= z1; ++iz) {
      for (int iy = y0; iy <= y1; ++iy) {
        const int m = std::max(std::abs(iy - c[1]), std::abs(iz - c[2]));
        const std::size_t row = (static_cast<std::size_t>(iz - lo_[2]) * wy + (iy - lo_[1])) * wx;
        for (int ix = x0; ix <= x1; ++ix) {
          const int d = std::max(std::abs(ix - c[0]), m);
          values_[row + (ix - lo_[0])] += profile_[d];
          coverage_[row + (ix - lo_[0])] += 1;
        }
      }
    }
  }
}

int InfluenceMap::lowest_cell(const Eigen::Vector3d& centroid) const {
  int best = -1;
  double best_value = 0, best_d2 = 0;
  const int wx = hi_[0] - lo_[0] + 1, wy = hi_[1] - lo_[1] + 1;
  for (int iz = lo_[2]; iz <= hi_[2]; ++iz) {
    for (int iy = lo_[1]; iy <= hi_[1]; ++iy) {
      for (int ix = lo_[0]; ix <= hi_[0]; ++ix) {
        const std::size_t o =
            (static_cast<std::size_t>(iz - lo_[2]) * wy + (iy - lo_[1])) * wx + (ix - lo_[0]);
        if (coverage_[o] == 0) continue;
        const double v = values_[o];
        if (best >= 0 && v > best_value) continue;
        const int linear = linear_index({ix, iy, iz});
        const double d2 = (cell_center(linear) - centroid).squaredNorm();
        // Cells are visited in increasing linear order, so "strictly better"
        // leaves equal (value, distance) ties with the lowest index.
        if (best < 0 || v < best_value || d2 < best_d2) {
          best = linear;
          best_value = v;
          best_d2 = d2;
        }
      }
    }
  }
  return best;
}

}  // namespace micro3d
