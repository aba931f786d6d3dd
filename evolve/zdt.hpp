#pragma once
// Binary-coded ZDT test problems (Zitzler, Deb and Thiele 2000), as in Deb et
// al. 2002: ZDT1-3 with 30 variables of 30 bits on [0, 1], ZDT5 with one
// 30-bit and ten 5-bit substrings. All are minimisation problems; here the
// objectives are negated so that NSGA-II maximises them, and hypervolumes
// are reported for the original (minimised) objectives.
#include <array>
#include <memory>
#include <string>

#include "evolve/problem.hpp"

namespace micro3d {

enum class Zdt { k1, k2, k3, k5 };

// "zdt1", "zdt2", "zdt3", "zdt5"; throws InputError otherwise.
Zdt parse_zdt(const std::string& name);

class ZdtProblem : public Problem {
 public:
  explicit ZdtProblem(Zdt which) : which_(which) {}

  int genome_bits() const override;
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"f1", "f2"}; }
  // The negated reference point: (1, 1) for ZDT1-3, (32, 11) for ZDT5.
  std::vector<double> reference_point() const override;
  void evaluate(std::span<const Genome> genomes, int generation, std::span<double> out) override;

  // The minimised objectives (f1, f2) of one genome.
  std::array<double, 2> minimised(const Genome& g) const;
  // Hypervolume of the true Pareto front against the same reference.
  double optimal_hypervolume() const;

 private:
  Zdt which_;
};

}  // namespace micro3d
