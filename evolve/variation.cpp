#include "evolve/variation.hpp"

#include <algorithm>
#include <utility>

namespace micro3d {

void two_point_crossover(Genome& a, Genome& b, double p, Rng& rng) {
  const std::size_t n = a.size();
  if (rng.uniform() >= p || n < 3) return;
  std::size_t cut1 = 1 + rng.below(n - 1), cut2 = 1 + rng.below(n - 2);
  if (cut2 >= cut1) ++cut2;  // distinct, uniform over pairs
  if (cut1 > cut2) std::swap(cut1, cut2);
  std::swap_ranges(a.begin() + cut1, a.begin() + cut2, b.begin() + cut1);
}

void bit_flip_mutation(Genome& g, double p, Rng& rng) {
  // Each 64-bit draw decides two bits, each by a 32-bit uniform compared with
  // p scaled to 2^32 (p is applied with a resolution of 2^-32).
  if (p <= 0) return;
  const std::uint64_t threshold =
      p >= 1 ? (1ull << 32) : static_cast<std::uint64_t>(p * 4294967296.0);
  const std::size_t n = g.size();
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) {
    const std::uint64_t r = rng.next();
    g[i] ^= static_cast<std::uint8_t>((r & 0xffffffffu) < threshold);
    g[i + 1] ^= static_cast<std::uint8_t>((r >> 32) < threshold);
  }
  if (i < n) g[i] ^= static_cast<std::uint8_t>((rng.next() & 0xffffffffu) < threshold);
}

int crowded_tournament(const std::vector<int>& rank, const std::vector<double>& crowding,
                       Rng& rng) {
  const std::uint64_t n = rank.size();
  const int a = static_cast<int>(rng.below(n));
  if (n < 2) return a;
  int b = static_cast<int>(rng.below(n - 1));
  if (b >= a) ++b;
  if (rank[a] != rank[b]) return rank[a] < rank[b] ? a : b;
  if (crowding[a] != crowding[b]) return crowding[a] > crowding[b] ? a : b;
  return a;
}

}  // namespace micro3d
