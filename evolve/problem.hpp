#pragma once
// What NSGA-II optimises, in the spirit of pagmo2's problem/algorithm split:
// a problem knows nothing of the algorithm, and the algorithm only sees this.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace micro3d {

// A fixed-length bit string, one element per bit (0 or 1).
using Genome = std::vector<std::uint8_t>;

class Problem {
 public:
  virtual ~Problem() = default;

  virtual int genome_bits() const = 0;
  // Every objective is maximised.
  virtual int objective_count() const = 0;
  virtual std::vector<std::string> objective_names() const = 0;
  // The point the hypervolume is measured from (dominated by every sensible
  // solution).
  virtual std::vector<double> reference_point() const = 0;

  // Writes the objectives of genomes[i] into out[i * objective_count() ...].
  // Must depend only on the genome and on `generation` (never on the order
  // or the thread a genome is evaluated on).
  virtual void evaluate(std::span<const Genome> genomes, int generation, std::span<double> out) = 0;

  // Genomes with equal bits and equal epoch have equal objectives; a cache
  // may reuse them. Problems whose evaluation changes with the generation
  // return the generation.
  virtual std::uint64_t evaluation_epoch(int /*generation*/) const { return 0; }
};

}  // namespace micro3d
