#pragma once
// Codings: how the engine's genomes are drawn and varied, given to NSGA-II
// (nsga2/nsga2.hpp) as a template argument. The engine does selection and
// survival on objective vectors only and never looks inside a genome; a
// coding binds to one problem (its length or box) and supplies
//   problem_type, genome_type, settings_type,
//   Coding(const problem_type&, const settings_type&),
//   genome_type random_genome(Rng&) const,
//   void vary(genome_type& a, genome_type& b, Rng&) const   (two parents in,
//     two children out: crossover, then mutation of a, then of b).
#include <vector>

#include "base/rng.hpp"
#include "nsga2/problem.hpp"

namespace micro3d {

// NSGA-II on bit strings (the paper's settings are the defaults).
struct Nsga2Settings {
  int population = 50;
  double crossover_probability = 0.9;
  double mutation_probability = 0.05;  // per bit
  bool cache = true;                   // never evaluate a genome twice (deterministic problems)
  // Empty: one two-point crossover on the whole string (the paper's).
  // Otherwise the lengths of the variables' consecutive substrings (summing
  // to the genome length), each crossed on its own (per_variable_crossover,
  // as Deb et al.'s binary NSGA-II).
  std::vector<int> variable_bits = {};
};

// NSGA-II on real vectors; the defaults are pagmo2's nsga2 as Deb et al. 2002
// ran it (p_c 0.9, eta_c 20, p_m 1/n, eta_m 20).
struct RealNsga2Settings {
  int population = 100;
  double crossover_probability = 0.9;  // per pair of parents
  double crossover_eta = 20;           // SBX distribution index
  double mutation_probability = -1;    // per variable; negative: 1 / number of variables
  double mutation_eta = 20;            // polynomial mutation distribution index
  bool cache = true;
};

// Uniform random bits; two-point crossover (of the string or of each
// variable) and bit-flip mutation. Throws std::invalid_argument if
// variable_bits does not add up to the genome length.
class BinaryCoding {
 public:
  using problem_type = Problem;
  using genome_type = Genome;
  using settings_type = Nsga2Settings;

  BinaryCoding(const Problem& problem, const Nsga2Settings& settings);
  Genome random_genome(Rng& rng) const;
  void vary(Genome& a, Genome& b, Rng& rng) const;

 private:
  int bits_;
  double crossover_probability_, mutation_probability_;
  std::vector<int> variable_bits_;
};

// Uniform points of the box; SBX and polynomial mutation. Throws
// std::invalid_argument for an empty or inverted box or a negative index.
class RealCoding {
 public:
  using problem_type = RealProblem;
  using genome_type = RealVector;
  using settings_type = RealNsga2Settings;

  RealCoding(const RealProblem& problem, const RealNsga2Settings& settings);
  RealVector random_genome(Rng& rng) const;
  void vary(RealVector& a, RealVector& b, Rng& rng) const;
  double mutation_probability() const { return mutation_probability_; }  // per variable

 private:
  Bounds bounds_;
  double crossover_probability_, crossover_eta_, mutation_probability_, mutation_eta_;
};

}  // namespace micro3d
