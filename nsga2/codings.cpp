#include "nsga2/codings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "nsga2/variation.hpp"

namespace micro3d {

BinaryCoding::BinaryCoding(const Problem& problem, const Nsga2Settings& settings)
    : bits_(problem.genome_bits()),
      crossover_probability_(settings.crossover_probability),
      mutation_probability_(settings.mutation_probability),
      variable_bits_(settings.variable_bits) {
  int total = 0;
  for (const int length : variable_bits_) {
    if (length < 1) throw std::invalid_argument("a variable needs at least one bit");
    total += length;
  }
  if (!variable_bits_.empty() && total != bits_)
    throw std::invalid_argument("variable_bits add up to " + std::to_string(total) +
                                " bits, the genome has " + std::to_string(bits_));
}

Genome BinaryCoding::random_genome(Rng& rng) const {
  Genome g(bits_);
  for (auto& bit : g) bit = static_cast<std::uint8_t>(rng.next() >> 63);
  return g;
}

void BinaryCoding::vary(Genome& a, Genome& b, Rng& rng) const {
  if (variable_bits_.empty()) {
    two_point_crossover(a, b, crossover_probability_, rng);
  } else {
    per_variable_crossover(a, b, variable_bits_, crossover_probability_, rng);
  }
  bit_flip_mutation(a, mutation_probability_, rng);
  bit_flip_mutation(b, mutation_probability_, rng);
}

RealCoding::RealCoding(const RealProblem& problem, const RealNsga2Settings& settings)
    : bounds_(problem.bounds()),
      crossover_probability_(settings.crossover_probability),
      crossover_eta_(settings.crossover_eta),
      mutation_probability_(settings.mutation_probability),
      mutation_eta_(settings.mutation_eta) {
  const std::size_t n = bounds_.lower.size();
  if (n == 0 || bounds_.upper.size() != n)
    throw std::invalid_argument(
        "a real-coded problem needs one lower and one upper bound a variable");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(bounds_.lower[i]) && std::isfinite(bounds_.upper[i]) &&
          bounds_.lower[i] < bounds_.upper[i]))
      throw std::invalid_argument("variable " + std::to_string(i) +
                                  ": bounds must be finite with lower < upper");
  if (!(crossover_eta_ >= 0) || !(mutation_eta_ >= 0))
    throw std::invalid_argument("distribution indexes must be >= 0");
  if (mutation_probability_ < 0) mutation_probability_ = 1.0 / static_cast<double>(n);
}

RealVector RealCoding::random_genome(Rng& rng) const {
  RealVector x(bounds_.lower.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = rng.uniform(bounds_.lower[i], bounds_.upper[i]);
  return x;
}

void RealCoding::vary(RealVector& a, RealVector& b, Rng& rng) const {
  sbx_crossover(a, b, bounds_, crossover_probability_, crossover_eta_, rng);
  polynomial_mutation(a, bounds_, mutation_probability_, mutation_eta_, rng);
  polynomial_mutation(b, bounds_, mutation_probability_, mutation_eta_, rng);
}

}  // namespace micro3d
