#include "nsga2/variation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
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

void per_variable_crossover(Genome& a, Genome& b, std::span<const int> lengths, double p,
                            Rng& rng) {
  std::size_t start = 0;
  for (const int length : lengths) {
    if (rng.uniform() < p && length >= 1) {
      // Distinct cut points, uniform over the pairs of 0..length.
      std::size_t cut1 = rng.below(length + 1), cut2 = rng.below(length);
      if (cut2 >= cut1) ++cut2;
      if (cut1 > cut2) std::swap(cut1, cut2);
      std::swap_ranges(a.begin() + start + cut1, a.begin() + start + cut2,
                       b.begin() + start + cut1);
    }
    start += length;
  }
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

namespace {

// The inverse of SBX's spread distribution truncated to beta <= beta_max.
// Untruncated, the spread beta of index eta has the distribution function
// F(beta) = beta^(eta + 1) / 2 up to 1 and 1 - beta^-(eta + 1) / 2 beyond, so
// the truncated mass is F(beta_max) = alpha / 2 with alpha = 2 -
// beta_max^-(eta + 1), and solving F(beta) = u alpha / 2 gives the two cases.
double truncated_spread(double u, double beta_max, double eta) {
  const double alpha = 2 - std::pow(beta_max, -(eta + 1));
  const double inverse_exponent = 1 / (eta + 1);
  return u * alpha <= 1 ? std::pow(u * alpha, inverse_exponent)
                        : std::pow(1 / (2 - u * alpha), inverse_exponent);
}

// Smallest parent gap SBX acts on: identical parents (and those within
// rounding) have no spread to scale.
constexpr double kMinimumGap = 1e-14;

}  // namespace

void sbx_crossover(RealVector& a, RealVector& b, const Bounds& bounds, double p, double eta,
                   Rng& rng) {
  if (rng.uniform() >= p) return;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (rng.uniform() >= 0.5 || std::abs(a[i] - b[i]) <= kMinimumGap) continue;
    const double lo = bounds.lower[i], hi = bounds.upper[i];
    const double y1 = std::min(a[i], b[i]), y2 = std::max(a[i], b[i]), gap = y2 - y1;
    // One uniform for both children keeps them symmetric about the parents'
    // mean wherever the two truncations agree (equal room on both sides).
    const double u = rng.uniform();
    const double low_child =
        0.5 * (y1 + y2 - truncated_spread(u, 1 + 2 * (y1 - lo) / gap, eta) * gap);
    const double high_child =
        0.5 * (y1 + y2 + truncated_spread(u, 1 + 2 * (hi - y2) / gap, eta) * gap);
    const double c1 = std::clamp(low_child, lo, hi), c2 = std::clamp(high_child, lo, hi);
    const bool swap = rng.uniform() < 0.5;
    a[i] = swap ? c2 : c1;
    b[i] = swap ? c1 : c2;
  }
}

void polynomial_mutation(RealVector& x, const Bounds& bounds, double p, double eta, Rng& rng) {
  // Inverse distribution function of the polynomial perturbation of index
  // eta, truncated at the bound on the side the uniform u picks (u < 1/2:
  // downwards, to at most y - lower; otherwise upwards, to at most upper - y).
  const double exponent = eta + 1, inverse_exponent = 1 / exponent;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (rng.uniform() >= p) continue;
    const double lo = bounds.lower[i], hi = bounds.upper[i], range = hi - lo;
    const double u = rng.uniform();
    double delta;
    if (u < 0.5) {
      const double below = (x[i] - lo) / range;  // the most delta may take away
      delta = std::pow(2 * u + (1 - 2 * u) * std::pow(1 - below, exponent), inverse_exponent) - 1;
    } else {
      const double above = (hi - x[i]) / range;  // the most delta may add
      delta = 1 - std::pow(2 * (1 - u) + 2 * (u - 0.5) * std::pow(1 - above, exponent),
                           inverse_exponent);
    }
    x[i] = std::clamp(x[i] + delta * range, lo, hi);
  }
}

std::vector<int> tournament_winners(const std::vector<int>& rank,
                                    const std::vector<double>& crowding, int count, Rng& rng) {
  const int n = static_cast<int>(rank.size());
  std::vector<int> winners(count, 0);
  if (n < 2) return winners;
  std::vector<int> deck(n);
  std::size_t next = deck.size();
  auto deal = [&] {
    if (next == deck.size()) {
      std::iota(deck.begin(), deck.end(), 0);
      for (int i = n - 1; i > 0; --i) std::swap(deck[i], deck[rng.below(i + 1)]);
      next = 0;
    }
    return deck[next++];
  };
  for (int& winner : winners) {
    const int a = deal();
    int b = deal();
    if (b == a) {
      // Only when a new permutation began with a (odd n): take its second.
      std::swap(deck[0], deck[1]);
      b = deck[0];
    }
    if (rank[a] != rank[b]) {
      winner = rank[a] < rank[b] ? a : b;
    } else {
      winner = crowding[b] > crowding[a] ? b : a;
    }
  }
  return winners;
}

}  // namespace micro3d
