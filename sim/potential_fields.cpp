#include "sim/potential_fields.hpp"

#include <cmath>

namespace micro3d {
namespace {

double ratio_law(const FieldParam& f, double fraction) {
  const double x = 1.0 + fraction;
  return f.c * integer_power(x, 1.0 / x, f.e);
}

}  // namespace

void FieldBlock::reserve(int capacity) {
  const int padded_capacity = (capacity + kLanes - 1) / kLanes * kLanes;
  for (auto* v : {&x, &y, &z, &friend_terms, &enemy_terms, &mask}) v->reserve(padded_capacity);
  unit.reserve(padded_capacity);
}

double friend_terms(const ControllerParams& p, double h, double w) {
  const auto& f = p.fields;
  return ratio_law(f[kFriendHealthAttract], h) - ratio_law(f[kFriendHealthRepel], h) +
         ratio_law(f[kFriendCooldownAttract], w) - ratio_law(f[kFriendCooldownRepel], w);
}

double enemy_terms(const ControllerParams& p, double h, double w) {
  const auto& f = p.fields;
  return ratio_law(f[kEnemyHealthAttract], h) - ratio_law(f[kEnemyHealthRepel], h) +
         ratio_law(f[kEnemyCooldownAttract], w) - ratio_law(f[kEnemyCooldownRepel], w);
}

BlockSum accumulate_block(const FieldBlock& block, const std::vector<double>& terms, double px,
                          double py, double pz, const PairLaw& law, double* d2_out) {
  // kLanes independent partial sums, combined in a fixed order at the end: the
  // result does not depend on how the compiler vectorises the lane loop.
  double ax[kLanes] = {}, ay[kLanes] = {}, az[kLanes] = {};
  const double ca = law.attract.c, cr = law.repel.c;
  const int ea = law.attract.e, er = law.repel.e;
  const double* bx = block.x.data();
  const double* by = block.y.data();
  const double* bz = block.z.data();
  const double* bt = terms.data();
  const double* bm = block.mask.data();
  for (int j0 = 0; j0 < block.padded; j0 += kLanes) {
    for (int k = 0; k < kLanes; ++k) {
      const int j = j0 + k;
      const double dx = bx[j] - px, dy = by[j] - py, dz = bz[j] - pz;
      const double d2 = dx * dx + dy * dy + dz * dz;
      const double d = std::sqrt(d2);
      const double x = 1.0 + d * 1e-3;
      const double inv_x = 1.0 / x;
      const double inv_d = d2 > 0.0 ? 1.0 / d : 0.0;
      const double magnitude =
          ca * integer_power(x, inv_x, ea) - cr * integer_power(x, inv_x, er) + bt[j];
      const double scale = magnitude * inv_d * bm[j];
      ax[k] += scale * dx;
      ay[k] += scale * dy;
      az[k] += scale * dz;
      d2_out[j] = d2;
    }
  }
  BlockSum s;
  s.fx = (ax[0] + ax[1]) + (ax[2] + ax[3]);
  s.fy = (ay[0] + ay[1]) + (ay[2] + ay[3]);
  s.fz = (az[0] + az[1]) + (az[2] + az[3]);
  return s;
}

}  // namespace micro3d
