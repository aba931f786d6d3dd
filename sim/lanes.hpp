#pragma once
// Four lanes of doubles (GCC/Clang vector extension): one AVX register, or two
// SSE2 registers. Lane-wise +, -, *, / and sqrt are IEEE-exact, so code written
// on lanes gives the same bits as the same operations done one value at a time,
// whatever the instruction set. Private to sim's hot loops.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace micro3d::lanes {

inline constexpr int kWidth = 4;
using Lanes = double __attribute__((vector_size(kWidth * sizeof(double))));
using Mask = std::int64_t __attribute__((vector_size(kWidth * sizeof(double))));

inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store(double* p, Lanes v) {
  std::memcpy(p, &v, sizeof v);
}

inline Lanes splat(double v) {
  return Lanes{v, v, v, v};
}

// A fixed order of additions, so the sum does not depend on the compiler.
inline double sum(Lanes v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

inline Lanes sqrt(Lanes v) {
  for (int k = 0; k < kWidth; ++k) v[k] = std::sqrt(v[k]);
  return v;
}

// std::clamp lane by lane (same comparisons, so NaN passes through alike).
inline Lanes clamp(Lanes v, Lanes lo, Lanes hi) {
  v = v < lo ? lo : v;
  return hi < v ? hi : v;
}

}  // namespace micro3d::lanes
