#pragma once
// The paper's 3D influence map over one side's enemies. A source with health
// fraction R_h and remaining-cooldown fraction R_c starts at
// I_s = w1 R_h + w2 R_c + w3 and gives I_s - d I_s I_f to every cell at
// Chebyshev distance d <= r (cells); values are summed, never clamped.
// Only the box around the sources is stored, so a rebuild costs what the
// sources touch, not the whole world.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "sim/controller.hpp"
#include "sim/world.hpp"

namespace micro3d {

struct InfluenceSource {
  Eigen::Vector3d position;
  double health_fraction = 1;
  double cooldown_fraction = 0;
};

class InfluenceMap {
 public:
  explicit InfluenceMap(const WorldSpec& world);

  void build(const std::vector<InfluenceSource>& sources, const InfluenceMapParams& params);

  // The lowest-valued cell among those within r of at least one source; ties
  // go to the cell whose centre is nearest `centroid`, then to the lowest
  // linear index. -1 when there were no sources.
  int lowest_cell(const Eigen::Vector3d& centroid) const;

  std::array<int, 3> dims() const { return dims_; }
  std::array<int, 3> cell_of(const Eigen::Vector3d& p) const;
  int linear_index(const std::array<int, 3>& cell) const;
  Eigen::Vector3d cell_center(int linear) const;
  // Value and coverage of a cell of the full grid (0 / false outside the built box).
  double value(const std::array<int, 3>& cell) const;
  bool covered(const std::array<int, 3>& cell) const;

 private:
  int region_offset(const std::array<int, 3>& cell) const;

  Eigen::Vector3d origin_;
  double cell_size_;
  std::array<int, 3> dims_{};
  std::array<int, 3> lo_{}, hi_{};  // built box, inclusive; empty when lo > hi
  std::vector<double> values_;
  std::vector<int> coverage_;
  std::vector<double> profile_;  // per-source value at each Chebyshev distance
};

}  // namespace micro3d
