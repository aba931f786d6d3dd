#pragma once
// The paper's problem: a genome decodes (sim/chromosome.hpp) into the
// controller of the evolving side, which plays every scenario against the
// fixed controller of the other side; the objectives are the means of damage
// done and survival over the scenarios, from the evolving side's view.
#include <cstdint>
#include <vector>

#include "nsga2/problem.hpp"
#include "sim/skirmish.hpp"

namespace micro3d {

struct MicroProblemSpec {
  SkirmishModel model;  // world, unit types; the fixed side's controller is set
  int evolving_side = kPlayer;
  // The evolving side's unit types (the same in every scenario): a genome is
  // one 226-bit block per type, in this order (sim/chromosome.hpp).
  std::vector<int> composition;
  std::vector<ScenarioSpec> scenarios;
  // Placements derive from it: the run's seed, or the experiment's shared one.
  std::uint64_t seed = 1;
  bool redraw_placements = false;  // new placements every generation
  int threads = 1;
};

class MicroProblem : public Problem {
 public:
  explicit MicroProblem(MicroProblemSpec spec);

  int genome_bits() const override;
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"damage_done", "survival"}; }
  std::vector<double> reference_point() const override { return {0.0, 0.0}; }
  void evaluate(std::span<const Genome> genomes, int generation, std::span<double> out) override;
  std::uint64_t evaluation_epoch(int generation) const override;

  // The seed of scenario `index`'s placement in `generation`.
  std::uint64_t placement_seed(int index, int generation) const;
  const MicroProblemSpec& spec() const { return spec_; }

  // evaluate() in its pieces, for back-ends that play the skirmishes
  // elsewhere (micro/evaluation_backend.hpp): every scenario's units in
  // `generation`; one skirmish, `genome` on `placement`; and the objectives
  // of out.size() / 2 genomes from their skirmishes, genome g's scenario s at
  // g S + s, added in scenario order as evaluate() adds them (the same bits).
  std::vector<std::vector<UnitPlacement>> placements(int generation) const;
  SideObjectives play(const Genome& genome, const std::vector<UnitPlacement>& placement) const;
  static void mean_objectives(std::span<const SideObjectives> skirmishes, int scenarios,
                              std::span<double> out);

 private:
  MicroProblemSpec spec_;
};

}  // namespace micro3d
