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

// round(x 2^bits), halves away from zero; the caller guarantees |x 2^bits| < 2^53.
inline std::int64_t quantise(double x, int bits) {
  return std::llround(std::ldexp(x, bits));
}
inline double dequantise(std::int64_t q, int bits) {
  return std::ldexp(static_cast<double>(q), -bits);
}

// `frame` with every value moved to the grid the file stores it on: what a
// reader of a file written from `frame` returns (for the units it stores).
void snap_to_grid(Frame& frame, const Quantisation& q);

}  // namespace micro3d::replay
