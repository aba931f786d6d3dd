#pragma once
// The one random number generator of micro3d: xoshiro256** seeded through
// splitmix64. Its output sequence is fixed by its definition (unlike the
// distributions of <random>, whose algorithms differ between standard
// libraries), so a seed gives the same scenario on every platform.
#include <array>
#include <cstdint>

namespace micro3d {

// splitmix64 step: also used on its own to derive independent stream seeds.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A seed for stream `index` of a run seeded with `seed`; streams never overlap
// in practice and do not depend on the order in which they are asked for.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t s = seed ^ (0xD1B54A32D192ED03ull * (index + 1));
  splitmix64(s);
  return splitmix64(s);
}

class Rng {
 public:
  explicit constexpr Rng(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& word : s_) word = splitmix64(sm);
  }

  // The full generator state, to checkpoint and restore a stream exactly.
  using State = std::array<std::uint64_t, 4>;
  constexpr State state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  static constexpr Rng from_state(const State& state) {
    Rng r(0);
    for (int k = 0; k < 4; ++k) r.s_[k] = state[k];
    return r;
  }

  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n) without modulo bias (Lemire's method would need
  // 128-bit multiplication; rejection keeps it portable).
  constexpr std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = ~0ull - (~0ull % n);
    std::uint64_t x;
    do x = next();
    while (x >= limit);
    return x % n;
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
};

}  // namespace micro3d
