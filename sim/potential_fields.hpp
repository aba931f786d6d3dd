#pragma once
// The 13 potential fields, F = T + D + H + W, each of the form c x^e with the
// bounded bases of the authors' engine: x = 1 + d/1000 for distances, 1 + h for
// health and 1 + w for cooldown fractions (docs/MODEL.md).
//
// The pair loop is the simulator's hot spot. Per tick, each side's living
// units are gathered into a padded block; the health and cooldown terms of a
// unit depend only on that unit and on the viewer's side, so they are summed
// once per unit per tick (friend_terms, enemy_terms) and the pair loop only
// evaluates the two distance laws.
#include <vector>

#include "sim/controller.hpp"

namespace micro3d {

inline constexpr int kLanes = 4;  // the pair loop's fixed accumulation width

// x^e for the paper's integer exponents (-7..8) by repeated squaring; x > 0
// and inv_x == 1 / x. Exact products, so it vectorises without changing bits.
inline double integer_power(double x, double inv_x, int e) {
  const double b = e < 0 ? inv_x : x;
  const unsigned k = static_cast<unsigned>(e < 0 ? -e : e);
  const double b2 = b * b, b4 = b2 * b2, b8 = b4 * b4;
  double r = (k & 1u) ? b : 1.0;
  r *= (k & 2u) ? b2 : 1.0;
  r *= (k & 4u) ? b4 : 1.0;
  r *= (k & 8u) ? b8 : 1.0;
  return r;
}

// c x^e with the bounded distance base.
inline double distance_law(const FieldParam& f, double distance) {
  const double x = 1.0 + distance * 1e-3;
  return f.c * integer_power(x, 1.0 / x, f.e);
}

// The living units of one side, padded with inert entries to a multiple of kLanes.
struct FieldBlock {
  int count = 0;
  int padded = 0;
  std::vector<double> x, y, z;
  std::vector<double> friend_terms;  // H + W magnitude felt by a friend (controller of this side)
  std::vector<double> enemy_terms;   // H + W magnitude felt by an enemy (the other side's controller)
  std::vector<double> mask;          // 1 for a unit, 0 for padding
  std::vector<int> unit;             // unit index of each entry

  void reserve(int capacity);
};

// The H and W magnitudes one unit with health fraction h and cooldown
// fraction w exerts on a viewer whose controller is `p`.
double friend_terms(const ControllerParams& p, double h, double w);
double enemy_terms(const ControllerParams& p, double h, double w);

// Two distance laws applied to every entry of a block: attract - repel.
struct PairLaw {
  FieldParam attract, repel;
};

struct BlockSum {
  double fx = 0, fy = 0, fz = 0;
};

// Sum over the block's entries j of n_j * (attract(d_j) - repel(d_j) + terms[j]),
// n_j the unit vector from (px, py, pz) to entry j; an entry at distance 0
// (the unit itself) contributes nothing. Writes d_j^2 into d2_out[j].
BlockSum accumulate_block(const FieldBlock& block, const std::vector<double>& terms, double px,
                          double py, double pz, const PairLaw& law, double* d2_out);

}  // namespace micro3d
