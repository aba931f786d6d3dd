#pragma once
// The paper's 3D influence map over one side's enemies. A source with health
// fraction R_h and remaining-cooldown fraction R_c starts at
// I_s = w1 R_h + w2 R_c + w3 and gives I_s - d I_d, I_d = I_s I_f, to every
// cell at Chebyshev distance d <= r (cells); values are summed, never clamped.
//
// Values are held in fixed point (I_s and I_d rounded to multiples of
// 2^-40), so every sum is exact: the result does not depend on the order in
// which sources are added or on the algorithm that adds them, and ties
// between cells are real ties. That freedom is used for speed: sources whose
// cubes overlap are grouped into boxes, and each box is filled either cell by
// cell or, when r is large, by adding r + 1 cube indicators to a 3D
// difference array and taking prefix sums (8 corner updates per cube instead
// of (2r + 1)^3 cells), whichever costs less.
#include <array>
#include <cstdint>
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
  using Cell3 = std::array<int, 3>;

 public:
  static constexpr double kResolution = 0x1p-40;  // fixed-point step of I_s and I_d

  explicit InfluenceMap(const WorldSpec& world);

  // How boxes are filled; both ways give identical values (tests and
  // benchmarks pin one to compare them).
  enum class FillPolicy { kCheaper, kCells, kPrefixSums };
  void set_fill_policy(FillPolicy policy) { fill_policy_ = policy; }

  void build(const std::vector<InfluenceSource>& sources, const InfluenceMapParams& params);

  // The lowest-valued cell among those within r of at least one source; ties
  // go to the cell whose centre is nearest `centroid`, then to the lowest
  // linear index. -1 when there were no sources.
  int lowest_cell(const Eigen::Vector3d& centroid) const;
  // The lowest-valued cell as FastEcslent's setMinMax finds it: source by
  // source in the order given to build, each source's cube scanned by x,
  // then altitude (z), then y, keeping the first strictly lower cell. -1
  // when there were no sources.
  int lowest_cell_in_source_order() const;

  std::array<int, 3> dims() const { return dims_; }
  std::array<int, 3> cell_of(const Eigen::Vector3d& p) const;
  int linear_index(const std::array<int, 3>& cell) const;
  Eigen::Vector3d cell_center(int linear) const;
  // Value and coverage of a cell after the last build (0 / false when no
  // source reaches it).
  double value(const std::array<int, 3>& cell) const;
  bool covered(const std::array<int, 3>& cell) const;

 private:
  // Cells [lo, hi] (inclusive) and the sources reaching them. Storage has
  // one extra slab per axis for the difference array.
  struct Box {
    std::array<int, 3> lo{}, hi{};
    std::size_t offset = 0;
    int first = 0, count = 0;  // range of order_
    std::array<int, 3> dim() const {
      return {hi[0] - lo[0] + 2, hi[1] - lo[1] + 2, hi[2] - lo[2] + 2};
    }
  };

  void group_sources(int r);
  void fill_by_cells(const Box& box, int r);
  void fill_by_prefix_sums(const Box& box, int r);
  static std::int64_t unpack_value(std::int64_t word);  // the value part of a packed word
  template <typename W>
  static W unpack(W word);                     // the same, word by word of an integer vector
  std::int64_t value_at(std::size_t i) const;  // decoded value of a stored cell
  bool covered_at(std::size_t i) const;
  // Index of the stored cell in `box`, or -1 outside it.
  long stored_index(const std::array<int, 3>& cell) const;

  // Relative costs per cell written (filling cell by cell) and per cell of
  // the box (prefix sums), measured with benchmarks/sim_benchmark.
  static constexpr double kCellCost = 1.0, kPrefixCost = 1.2;

  FillPolicy fill_policy_ = FillPolicy::kCheaper;
  Eigen::Vector3d origin_;
  double cell_size_;
  std::array<int, 3> dims_{};
  int radius_ = 0;  // r of the last build

  // Per source of the last build.
  std::vector<std::array<int, 3>> cell_;
  std::vector<std::int64_t> start_, decrease_;  // I_s and I_d in fixed point
  std::vector<int> group_;                      // union-find parents while grouping
  std::vector<Cell3> box_lo_scratch_, box_hi_scratch_;
  std::vector<int> roots_scratch_;
  std::vector<int> box_of_;  // per source of the last build: its box
  std::vector<int> order_;   // sources, box by box

  std::vector<Box> boxes_;
  std::vector<std::int64_t> value_;  // all boxes' cells, box after box
  std::vector<std::int32_t> count_;  // sources reaching each cell, unless packed_
  // Packed words: value + count * 2^53, for |value| < 2^52 and count < 1024.
  static constexpr int kCountShift = 53;
  static constexpr std::int64_t kCountUnit = std::int64_t{1} << kCountShift;
  static constexpr std::int64_t kHalfCountUnit = kCountUnit / 2;
  bool packed_ = false;
  std::vector<std::int64_t> pattern_;
  static constexpr int kChunk = 64;  // words per step of lowest_cell's scan
  static constexpr std::int64_t kNone = INT64_MAX;
  std::int64_t chunk_lowest(std::size_t chunk) const;
  std::uint64_t chunk_holding(std::size_t chunk, std::int64_t value) const;
  mutable std::vector<std::int64_t> chunk_lowest_;      // lowest_cell scratch
  mutable std::array<std::vector<double>, 3> axis_d2_;  // lowest_cell scratch, per axis
};

}  // namespace micro3d
