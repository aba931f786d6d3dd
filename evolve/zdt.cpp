#include "evolve/zdt.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "evolve/pareto.hpp"
#include "sim/input_error.hpp"

namespace micro3d {
namespace {

constexpr int kVariables = 30, kBitsPerVariable = 30;
constexpr int kZdt5Head = 30, kZdt5Tail = 5, kZdt5Tails = 10;

double decode_unit(const Genome& g, int first) {
  double v = 0;
  for (int k = 0; k < kBitsPerVariable; ++k) v = 2 * v + g[first + k];
  return v / (std::ldexp(1.0, kBitsPerVariable) - 1);
}

// f2 of ZDT1-3 for a given f1 and g (g = 1 on the Pareto front).
double zdt_f2(Zdt which, double f1, double g) {
  const double ratio = f1 / g;
  switch (which) {
    case Zdt::k1:
      return g * (1 - std::sqrt(ratio));
    case Zdt::k2:
      return g * (1 - ratio * ratio);
    default:
      return g * (1 - std::sqrt(ratio) - ratio * std::sin(10 * std::numbers::pi * f1));
  }
}

int ones(const Genome& g, int first, int count) {
  int n = 0;
  for (int k = 0; k < count; ++k) n += g[first + k];
  return n;
}

}  // namespace

Zdt parse_zdt(const std::string& name) {
  if (name == "zdt1") return Zdt::k1;
  if (name == "zdt2") return Zdt::k2;
  if (name == "zdt3") return Zdt::k3;
  if (name == "zdt5") return Zdt::k5;
  throw InputError("unknown problem '" + name + "' (known: zdt1, zdt2, zdt3, zdt5)");
}

int ZdtProblem::genome_bits() const {
  return which_ == Zdt::k5 ? kZdt5Head + kZdt5Tail * kZdt5Tails : kVariables * kBitsPerVariable;
}

std::vector<double> ZdtProblem::reference_point() const {
  // ZDT1-3: (1, 1), the usual choice. ZDT5: f1 in [1, 31] and f2 = g / f1
  // with g >= 10 on the front; (32, 11) makes every front point count.
  return which_ == Zdt::k5 ? std::vector<double>{-32.0, -11.0} : std::vector<double>{-1.0, -1.0};
}

std::array<double, 2> ZdtProblem::minimised(const Genome& g) const {
  if (which_ == Zdt::k5) {
    const double f1 = 1 + ones(g, 0, kZdt5Head);
    double gsum = 0;
    for (int i = 0; i < kZdt5Tails; ++i) {
      const int u = ones(g, kZdt5Head + i * kZdt5Tail, kZdt5Tail);
      gsum += u < kZdt5Tail ? 2 + u : 1;
    }
    return {f1, gsum / f1};
  }
  const double f1 = decode_unit(g, 0);
  double sum = 0;
  for (int i = 1; i < kVariables; ++i) sum += decode_unit(g, i * kBitsPerVariable);
  return {f1, zdt_f2(which_, f1, 1 + 9 * sum / (kVariables - 1))};
}

void ZdtProblem::evaluate(std::span<const Genome> genomes, int, std::span<double> out) {
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const auto f = minimised(genomes[i]);
    out[2 * i] = -f[0];
    out[2 * i + 1] = -f[1];
  }
}

double ZdtProblem::optimal_hypervolume() const {
  std::vector<double> points;  // negated, so hypervolume_2d (maximising) applies
  if (which_ == Zdt::k5) {
    for (int f1 = 1; f1 <= 31; ++f1) points.push_back(-f1), points.push_back(-10.0 / f1);
  } else {
    const int samples = 100000;
    for (int k = 0; k <= samples; ++k) {
      const double f1 = static_cast<double>(k) / samples;
      points.push_back(-f1), points.push_back(-zdt_f2(which_, f1, 1.0));
    }
  }
  const std::vector<double> r = reference_point();
  const double ref[2] = {r[0], r[1]};
  return hypervolume_2d(points, ref);
}

}  // namespace micro3d
