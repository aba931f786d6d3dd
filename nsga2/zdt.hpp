#pragma once
// The ZDT test problems (Zitzler, Deb and Thiele 2000), binary-coded as in
// Deb et al. 2002 (ZDT1-3 with 30 variables of 30 bits on [0, 1], ZDT5 with
// one 30-bit and ten 5-bit substrings) and real-coded as in pagmo2 (ZDT1-3
// on [0, 1]^n, n = 30 by default). All are minimisation problems; here the
// objectives are negated so that NSGA-II maximises them, and hypervolumes
// and convergence are reported for the original (minimised) objectives.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "nsga2/problem.hpp"

namespace micro3d {

enum class Zdt { k1, k2, k3, k5 };

// "zdt1", "zdt2", "zdt3", "zdt5"; throws InputError otherwise.
Zdt parse_zdt(const std::string& name);

// The negated reference point: (1, 1) for ZDT1-3, (32, 11) for ZDT5.
std::vector<double> zdt_reference_point(Zdt which);
// Hypervolume of the true Pareto front against that reference.
double zdt_optimal_hypervolume(Zdt which);

// Neighbouring samples of zdt_pareto_front are at most this far apart in
// objective space (within each of ZDT3's five pieces), so sampling adds at
// most half of it to a convergence distance.
constexpr double kParetoFrontSpacing = 1e-4;

// The true Pareto front, minimised (f1, f2) rows in increasing f1. ZDT1-3:
// the curve g = 1 (f2 = 1 - sqrt(f1), 1 - f1^2, 1 - sqrt(f1) - f1 sin(10 pi
// f1) for f1 in [0, 1]) sampled by bisection until neighbours are at most
// `spacing` apart, then, for ZDT3, the samples some other sample dominates
// dropped, which leaves its five disconnected pieces. ZDT5: its 31 points
// (f1, 10 / f1), f1 = 1..31.
std::vector<double> zdt_pareto_front(Zdt which, double spacing = kParetoFrontSpacing);

class ZdtProblem : public Problem {
 public:
  explicit ZdtProblem(Zdt which) : which_(which) {}

  int genome_bits() const override;
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"f1", "f2"}; }
  std::vector<double> reference_point() const override { return zdt_reference_point(which_); }
  void evaluate(std::span<const Genome> genomes, int generation, std::span<double> out) override;

  // The lengths of the variables' substrings, in order (30 of 30 bits;
  // ZDT5: 30, then ten of 5).
  std::vector<int> variable_bits() const;
  // The minimised objectives (f1, f2) of one genome.
  std::array<double, 2> minimised(const Genome& g) const;
  double optimal_hypervolume() const { return zdt_optimal_hypervolume(which_); }

 private:
  Zdt which_;
};

// ZDT1, ZDT2 or ZDT3 on [0, 1]^variables; throws InputError for ZDT5 (a
// binary problem) or fewer than 2 variables.
class RealZdtProblem : public RealProblem {
 public:
  explicit RealZdtProblem(Zdt which, int variables = 30);

  Bounds bounds() const override;
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"f1", "f2"}; }
  std::vector<double> reference_point() const override { return zdt_reference_point(which_); }
  void evaluate(std::span<const RealVector> xs, int generation, std::span<double> out) override;

  std::array<double, 2> minimised(std::span<const double> x) const;
  double optimal_hypervolume() const { return zdt_optimal_hypervolume(which_); }

 private:
  Zdt which_;
  int variables_;
};

}  // namespace micro3d
