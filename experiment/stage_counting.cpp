#include "experiment/stage_counting.hpp"

#include <chrono>

#include "micro/evaluation_batches.hpp"

namespace micro3d {
namespace {

// Adds the wall seconds of its lifetime to `seconds`.
class Stopwatch {
 public:
  explicit Stopwatch(double& seconds) : seconds_(seconds) {}
  ~Stopwatch() {
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

void evaluate_counted(MicroProblem& problem, std::span<const Genome> genomes, int generation,
                      std::span<double> out, Work kind, StageWork& work,
                      const std::function<void(std::size_t)>& after_batch) {
  {
    const Stopwatch watch(work.evaluation_seconds);
    if (after_batch) {
      evaluate_in_batches(
          problem, genomes, out,
          [&](std::span<const Genome> g, std::span<double> o) {
            problem.evaluate(g, generation, o);
          },
          after_batch);
    } else {
      problem.evaluate(genomes, generation, out);
    }
  }
  work[kind] += static_cast<std::int64_t>(genomes.size() * problem.spec().scenarios.size());
}

void CountedProblem::evaluate(std::span<const Genome> genomes, int generation,
                              std::span<double> out) {
  evaluate_counted(inner_, genomes, generation, out, kind_, work_);
}

void CountedGame::play(std::span<const GamePairing> pairings, int generation,
                       std::span<GameResult> out) {
  {
    const Stopwatch watch(work_.evaluation_seconds);
    inner_.play(pairings, generation, out);
  }
  work_[kind_] += static_cast<std::int64_t>(pairings.size());
}

}  // namespace micro3d
