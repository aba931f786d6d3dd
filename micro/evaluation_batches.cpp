#include "micro/evaluation_batches.hpp"

#include <algorithm>

#include "micro/evaluation_backend.hpp"

namespace micro3d {

std::size_t evaluation_batch_size(const MicroProblem& problem) {
  const int scenarios = std::max<int>(1, static_cast<int>(problem.spec().scenarios.size()));
  return static_cast<std::size_t>(
      std::max(1, 64 * evaluation_parallelism(problem.spec().threads) / scenarios));
}

void evaluate_in_batches(const MicroProblem& problem, std::span<const Genome> genomes,
                         std::span<double> out, const BatchEvaluation& evaluate_batch,
                         const std::function<void(std::size_t)>& after_batch) {
  const std::size_t batch = evaluation_batch_size(problem);
  for (std::size_t first = 0; first < genomes.size(); first += batch) {
    const std::size_t count = std::min(batch, genomes.size() - first);
    evaluate_batch(genomes.subspan(first, count), out.subspan(2 * first, 2 * count));
    after_batch(first + count);
  }
}

}  // namespace micro3d
