#pragma once
// The skirmishes a stage plays, counted and timed for its StageWork
// (experiment/stage.hpp) where they are played: a problem or game that
// forwards to the real one, so NSGA-II's cache and co-evolution's
// deduplication (above it) keep what they save out of the counts.
#include <functional>
#include <span>

#include "experiment/stage.hpp"
#include "micro/micro_game.hpp"
#include "micro/micro_problem.hpp"

namespace micro3d {

// `inner` (which outlives it), each evaluated genome counting one skirmish
// per scenario as `kind`.
class CountedProblem : public Problem {
 public:
  CountedProblem(MicroProblem& inner, Work kind, StageWork& work)
      : inner_(inner), kind_(kind), work_(work) {}

  int genome_bits() const override { return inner_.genome_bits(); }
  int objective_count() const override { return inner_.objective_count(); }
  std::vector<std::string> objective_names() const override { return inner_.objective_names(); }
  std::vector<double> reference_point() const override { return inner_.reference_point(); }
  void evaluate(std::span<const Genome> genomes, int generation, std::span<double> out) override;
  std::uint64_t evaluation_epoch(int generation) const override {
    return inner_.evaluation_epoch(generation);
  }

 private:
  MicroProblem& inner_;
  Work kind_;
  StageWork& work_;
};

// `inner` (which outlives it), each pairing counting one skirmish as `kind`.
class CountedGame : public TwoPlayerGame {
 public:
  CountedGame(MicroGame& inner, Work kind, StageWork& work)
      : inner_(inner), kind_(kind), work_(work) {}

  int genome_bits(int side) const override { return inner_.genome_bits(side); }
  int scenario_count() const override { return inner_.scenario_count(); }
  int objective_count() const override { return inner_.objective_count(); }
  std::vector<std::string> objective_names() const override { return inner_.objective_names(); }
  std::vector<double> reference_point() const override { return inner_.reference_point(); }
  void play(std::span<const GamePairing> pairings, int generation,
            std::span<GameResult> out) override;
  std::uint64_t epoch(int generation) const override { return inner_.epoch(generation); }

 private:
  MicroGame& inner_;
  Work kind_;
  StageWork& work_;
};

// problem.evaluate(genomes, generation, out), counted into `work` as `kind`;
// when `after_batch` is given, in batches, each followed by
// after_batch(genomes done so far) (the same bits,
// micro/evaluation_batches.hpp).
void evaluate_counted(MicroProblem& problem, std::span<const Genome> genomes, int generation,
                      std::span<double> out, Work kind, StageWork& work,
                      const std::function<void(std::size_t)>& after_batch = {});

}  // namespace micro3d
