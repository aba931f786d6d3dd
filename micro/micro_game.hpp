#pragma once
// The micro game for co-evolution (nsga2/coevolution.hpp): side 0 (the
// player) and side 1 (the opponent) are each steered by a genome, decoded
// with decode_side (sim/chromosome.hpp) into one parameter block per unit
// type of the side's composition (226 bits a type); a game is one skirmish
// of a training scenario, and each side's objectives are its damage done
// and survival (objectives_of). Placements as the micro problem's
// (micro/micro_problem.hpp): scenario k from derive_seed(seed, 1000 + k),
// or with redrawn placements from derive_seed(seed, 1000 + g S + k).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nsga2/two_player_game.hpp"
#include "sim/skirmish.hpp"

namespace micro3d {

struct MicroGameSpec {
  SkirmishModel model;  // world and unit types; both controllers come from genomes
  std::vector<ScenarioSpec> scenarios;
  std::array<std::vector<int>, kSideCount> composition;  // each side's unit types, in order
  std::uint64_t seed = 1;                                // placements derive from it
  bool redraw_placements = false;                        // new placements every generation
  int threads = 1;
};

class MicroGame : public TwoPlayerGame {
 public:
  explicit MicroGame(MicroGameSpec spec);

  int genome_bits(int side) const override;
  int scenario_count() const override { return static_cast<int>(spec_.scenarios.size()); }
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"damage_done", "survival"}; }
  std::vector<double> reference_point() const override { return {0.0, 0.0}; }
  void play(std::span<const GamePairing> pairings, int generation,
            std::span<GameResult> out) override;
  std::uint64_t epoch(int generation) const override;

  // The seed of scenario `index`'s placement in `generation`.
  std::uint64_t placement_seed(int index, int generation) const;
  const MicroGameSpec& spec() const { return spec_; }

 private:
  MicroGameSpec spec_;
};

}  // namespace micro3d
