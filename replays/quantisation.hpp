#pragma once
// The grids a replay stores values on: a value x is kept as round(x 2^bits).
// Version 1 writes the defaults; the bits are in the file, so a reader never
// assumes them.
#include <array>
#include <cmath>
#include <cstdint>

#include "replays/replay.hpp"

namespace micro3d::replay {

struct Quantisation {
  int position_bits = 8;  // 1/256 unit: positions within 0.002 of the simulator's
  int velocity_bits = 6;  // 1/64 unit per second
  int heading_bits = 8;   // 1/256 per component of the unit vector
  int hp_bits = 8;        // 1/256 hit point (hp and shot damage)
  int cooldown_bits = 8;  // 1/256 of the weapon's cooldown

  static constexpr int kMaxBits = 24;
};

// Quantised magnitudes are kept below 2^53 so that every prediction and its
// conversion back to double is exact.
inline constexpr double kMaxQuantised = 9007199254740992.0;  // 2^53

// 2^bits and 2^-bits exactly (bits <= kMaxBits), without a libm call.
inline double grid_scale(int bits) {
  return static_cast<double>(std::int64_t{1} << bits);
}
inline double grid_step(int bits) {
  return 1.0 / grid_scale(bits);
}
// round(x 2^bits), halves away from zero: llround, not nearbyint, because
// the result must not depend on the floating-point rounding mode of whatever
// program reads the file. The caller guarantees |x 2^bits| < 2^53.
inline std::int64_t quantise(double x, int bits) {
  return std::llround(x * grid_scale(bits));
}
inline double dequantise(std::int64_t q, int bits) {
  return static_cast<double>(q) * grid_step(bits);
}

// `frame` with every value moved to the grid the file stores it on: what a
// reader of a file written from `frame` returns (for the units it stores).
void snap_to_grid(Frame& frame, const Quantisation& q);

}  // namespace micro3d::replay
