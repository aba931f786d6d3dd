#pragma once
// Four lanes of doubles (GCC/Clang vector extension): one AVX register, or two
// SSE2 registers. Lane-wise +, -, *, / and sqrt are IEEE-exact, so code written
// on lanes gives the same bits as the same operations done one value at a time,
// whatever the instruction set. Private to sim's hot loops.
#include <cmath>
#include <cstdint>

namespace micro3d::lanes {

inline constexpr int kWidth = 4;
using Lanes = double __attribute__((vector_size(kWidth * sizeof(double))));
using Mask = std::int64_t __attribute__((vector_size(kWidth * sizeof(double))));

// Unaligned access through a vector of doubles, not memcpy: a double store
// then cannot alias the pointers inside a std::vector, so loops keep their
// array addresses in registers instead of reloading them after every store.
using UnalignedLanes = double __attribute__((vector_size(kWidth * sizeof(double)), aligned(8)));

inline Lanes load(const double* p) {
  return *reinterpret_cast<const UnalignedLanes*>(p);
}

inline void store(double* p, Lanes v) {
  *reinterpret_cast<UnalignedLanes*>(p) = v;
}

inline Lanes splat(double v) {
  return Lanes{v, v, v, v};
}

// A fixed order of additions, so the sum does not depend on the compiler.
inline double sum(Lanes v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// Lane-wise sqrt for Lanes and Wide.
template <typename V>
inline V sqrt(V v) {
  for (int k = 0; k < static_cast<int>(sizeof(V) / sizeof(double)); ++k) v[k] = std::sqrt(v[k]);
  return v;
}

// Twice the width, for the pair loops: their per-pair work is independent
// lane by lane, so eight pairs go through one AVX-512 register (or two AVX
// ones) at a time; the halves come back as Lanes so that running sums keep
// the four-lane order, and so the same bits, whatever the width.
inline constexpr int kWideWidth = 2 * kWidth;
using Wide = double __attribute__((vector_size(kWideWidth * sizeof(double))));
using UnalignedWide = double __attribute__((vector_size(kWideWidth * sizeof(double)), aligned(8)));

inline Wide load_wide(const double* p) {
  return *reinterpret_cast<const UnalignedWide*>(p);
}

inline void store_wide(double* p, Wide v) {
  *reinterpret_cast<UnalignedWide*>(p) = v;
}

inline Wide splat_wide(double v) {
  return Wide{v, v, v, v, v, v, v, v};
}

inline Lanes low_half(Wide v) {
  return __builtin_shufflevector(v, v, 0, 1, 2, 3);
}

inline Lanes high_half(Wide v) {
  return __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

inline void store(double* p, Wide v) {
  store_wide(p, v);
}

// Code written once for either width: load_as<V>, splat_as<V>, and the
// lane-wise helpers below take Lanes or Wide.
template <typename V>
inline V load_as(const double* p) {
  if constexpr (sizeof(V) == sizeof(Wide)) {
    return load_wide(p);
  } else {
    return load(p);
  }
}

template <typename V>
inline V splat_as(double v) {
  if constexpr (sizeof(V) == sizeof(Wide)) {
    return splat_wide(v);
  } else {
    return splat(v);
  }
}

// std::clamp lane by lane (same comparisons, so NaN passes through alike).
template <typename V>
inline V clamp(V v, V lo, V hi) {
  v = v < lo ? lo : v;
  return hi < v ? hi : v;
}

}  // namespace micro3d::lanes
