#pragma once
// What NSGA-II optimises, in the spirit of pagmo2's problem/algorithm split:
// a problem knows nothing of the algorithm, and the algorithm only sees this.
// A problem states its genome type (bit strings or real vectors in a box),
// its objectives and its evaluation; how genomes are drawn and varied is the
// coding's business (nsga2/codings.hpp), not the problem's.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace micro3d {

// A fixed-length bit string, one element per bit (0 or 1).
using Genome = std::vector<std::uint8_t>;
// A point of a box in R^n.
using RealVector = std::vector<double>;

// What every problem states, whatever its genome type G.
template <class G>
class BasicProblem {
 public:
  using genome_type = G;
  virtual ~BasicProblem() = default;

  // Every objective is maximised.
  virtual int objective_count() const = 0;
  virtual std::vector<std::string> objective_names() const = 0;
  // The point the hypervolume is measured from (dominated by every sensible
  // solution).
  virtual std::vector<double> reference_point() const = 0;

  // Writes the objectives of genomes[i] into out[i * objective_count() ...].
  // Must depend only on the genome and on `generation` (never on the order
  // or the thread a genome is evaluated on).
  virtual void evaluate(std::span<const G> genomes, int generation, std::span<double> out) = 0;

  // Genomes with equal contents and equal epoch have equal objectives; a
  // cache may reuse them. Problems whose evaluation changes with the
  // generation return the generation.
  virtual std::uint64_t evaluation_epoch(int /*generation*/) const { return 0; }
};

// Bit strings of a fixed length.
class Problem : public BasicProblem<Genome> {
 public:
  virtual int genome_bits() const = 0;
};

// The box of a real-coded problem: lower[i] < upper[i] for every variable.
struct Bounds {
  std::vector<double> lower, upper;
};

// Real vectors within a box (pagmo2's box-bounded continuous problem).
class RealProblem : public BasicProblem<RealVector> {
 public:
  virtual Bounds bounds() const = 0;
};

}  // namespace micro3d
