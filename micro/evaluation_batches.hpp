#pragma once
// An evaluation split into batches so that long work can report progress
// between them. The bits are those of one call: each skirmish depends on its
// genome and its scenario's placement alone, and a batch keeps the
// generation. A batch holds enough skirmishes (64 per evaluating thread or
// rank) that the split costs no parallelism.
#include <cstddef>
#include <functional>
#include <span>

#include "micro/micro_problem.hpp"

namespace micro3d {

// Genomes per batch for `problem`.
std::size_t evaluation_batch_size(const MicroProblem& problem);

// problem.evaluate(genomes, generation, out), batch by batch through
// `evaluate_batch` (which must score the genomes it is given into its out,
// two values each), calling after_batch(genomes done so far) after each.
using BatchEvaluation = std::function<void(std::span<const Genome>, std::span<double>)>;
void evaluate_in_batches(const MicroProblem& problem, std::span<const Genome> genomes,
                         std::span<double> out, const BatchEvaluation& evaluate_batch,
                         const std::function<void(std::size_t)>& after_batch);

}  // namespace micro3d
