#include "nsga2/zdt.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "base/input_error.hpp"
#include "nsga2/pareto.hpp"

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

// ZDT1-3 at x in [0, 1]^n: f1 = x0, g = 1 + 9 (x1 + ... + x_{n-1}) / (n - 1).
std::array<double, 2> zdt_objectives(Zdt which, std::span<const double> x) {
  const double f1 = x[0];
  double sum = 0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
  return {f1, zdt_f2(which, f1, 1 + 9 * sum / static_cast<double>(x.size() - 1))};
}

int ones(const Genome& g, int first, int count) {
  int n = 0;
  for (int k = 0; k < count; ++k) n += g[first + k];
  return n;
}

void write_negated(const std::array<double, 2>& f, std::span<double> out, std::size_t i) {
  out[2 * i] = -f[0];
  out[2 * i + 1] = -f[1];
}

// Appends the points of curve(t), t in (a, b], bisecting until neighbours
// (starting from curve(a)) are at most `spacing` apart.
void bisect(const std::function<std::array<double, 2>(double)>& curve, double a, double b,
            const std::array<double, 2>& pa, double spacing, std::vector<double>& out) {
  const std::array<double, 2> pb = curve(b);
  if (std::hypot(pb[0] - pa[0], pb[1] - pa[1]) > spacing && b - a > 1e-15) {
    const double mid = 0.5 * (a + b);
    bisect(curve, a, mid, pa, spacing, out);
    bisect(curve, mid, b, curve(mid), spacing, out);
    return;
  }
  out.push_back(pb[0]), out.push_back(pb[1]);
}

}  // namespace

Zdt parse_zdt(const std::string& name) {
  if (name == "zdt1") return Zdt::k1;
  if (name == "zdt2") return Zdt::k2;
  if (name == "zdt3") return Zdt::k3;
  if (name == "zdt5") return Zdt::k5;
  throw InputError("unknown problem '" + name + "' (known: zdt1, zdt2, zdt3, zdt5)");
}

std::vector<double> zdt_reference_point(Zdt which) {
  // ZDT1-3: (1, 1), the usual choice. ZDT5: f1 in [1, 31] and f2 = g / f1
  // with g >= 10 on the front; (32, 11) makes every front point count.
  return which == Zdt::k5 ? std::vector<double>{-32.0, -11.0} : std::vector<double>{-1.0, -1.0};
}

double zdt_optimal_hypervolume(Zdt which) {
  std::vector<double> points;  // negated, so hypervolume_2d (maximising) applies
  if (which == Zdt::k5) {
    for (int f1 = 1; f1 <= 31; ++f1) points.push_back(-f1), points.push_back(-10.0 / f1);
  } else {
    const int samples = 100000;
    for (int k = 0; k <= samples; ++k) {
      const double f1 = static_cast<double>(k) / samples;
      points.push_back(-f1), points.push_back(-zdt_f2(which, f1, 1.0));
    }
  }
  const std::vector<double> r = zdt_reference_point(which);
  const double ref[2] = {r[0], r[1]};
  return hypervolume_2d(points, ref);
}

std::vector<double> zdt_pareto_front(Zdt which, double spacing) {
  std::vector<double> curve_points;
  if (which == Zdt::k5) {
    for (int f1 = 1; f1 <= 31; ++f1) curve_points.push_back(f1), curve_points.push_back(10.0 / f1);
    return curve_points;
  }
  auto curve = [which](double f1) { return std::array<double, 2>{f1, zdt_f2(which, f1, 1.0)}; };
  // A coarse grid first, so that bisection never stops on a chord that
  // happens to be short across a wiggle of ZDT3's curve.
  const int coarse = 1000;
  curve_points = {0.0, zdt_f2(which, 0.0, 1.0)};
  for (int k = 0; k < coarse; ++k) {
    const double a = static_cast<double>(k) / coarse, b = static_cast<double>(k + 1) / coarse;
    bisect(curve, a, b, curve(a), spacing, curve_points);
  }
  // In increasing f1, a sample is on the front exactly when its f2 is below
  // that of every earlier sample.
  std::vector<double> front;
  double lowest = INFINITY;
  for (std::size_t i = 0; i < curve_points.size(); i += 2) {
    if (curve_points[i + 1] >= lowest) continue;
    lowest = curve_points[i + 1];
    front.push_back(curve_points[i]), front.push_back(curve_points[i + 1]);
  }
  return front;
}

int ZdtProblem::genome_bits() const {
  return which_ == Zdt::k5 ? kZdt5Head + kZdt5Tail * kZdt5Tails : kVariables * kBitsPerVariable;
}

std::vector<int> ZdtProblem::variable_bits() const {
  if (which_ != Zdt::k5) return std::vector<int>(kVariables, kBitsPerVariable);
  std::vector<int> bits(1 + kZdt5Tails, kZdt5Tail);
  bits[0] = kZdt5Head;
  return bits;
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
  std::array<double, kVariables> x;
  for (int i = 0; i < kVariables; ++i) x[i] = decode_unit(g, i * kBitsPerVariable);
  return zdt_objectives(which_, x);
}

void ZdtProblem::evaluate(std::span<const Genome> genomes, int, std::span<double> out) {
  for (std::size_t i = 0; i < genomes.size(); ++i) write_negated(minimised(genomes[i]), out, i);
}

RealZdtProblem::RealZdtProblem(Zdt which, int variables) : which_(which), variables_(variables) {
  if (which == Zdt::k5) throw InputError("zdt5 is binary-coded only (use --coding binary)");
  if (variables < 2) throw InputError("a ZDT problem needs at least 2 variables");
}

Bounds RealZdtProblem::bounds() const {
  return {std::vector<double>(variables_, 0.0), std::vector<double>(variables_, 1.0)};
}

std::array<double, 2> RealZdtProblem::minimised(std::span<const double> x) const {
  return zdt_objectives(which_, x);
}

void RealZdtProblem::evaluate(std::span<const RealVector> xs, int, std::span<double> out) {
  for (std::size_t i = 0; i < xs.size(); ++i) write_negated(minimised(xs[i]), out, i);
}

}  // namespace micro3d
