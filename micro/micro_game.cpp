#include "micro/micro_game.hpp"

#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "nsga2/parallel.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

// The micro problem's placement streams (micro/micro_problem.cpp).
constexpr std::uint64_t kPlacementStreams = 1000;

}  // namespace

MicroGame::MicroGame(MicroGameSpec spec) : spec_(std::move(spec)) {}

int MicroGame::genome_bits(int side) const {
  return chromosome_bits(static_cast<int>(spec_.composition[side].size()));
}

std::uint64_t MicroGame::epoch(int generation) const {
  return spec_.redraw_placements ? static_cast<std::uint64_t>(generation) : 0;
}

std::uint64_t MicroGame::placement_seed(int index, int generation) const {
  return derive_seed(spec_.seed, kPlacementStreams + epoch(generation) * spec_.scenarios.size() +
                                     static_cast<std::uint64_t>(index));
}

void MicroGame::play(std::span<const GamePairing> pairings, int generation,
                     std::span<GameResult> out) {
  const int scenarios = scenario_count();
  std::vector<std::vector<UnitPlacement>> placements(scenarios);
  for (int s = 0; s < scenarios; ++s)
    placements[s] = place_units(spec_.scenarios[s], placement_seed(s, generation));
  parallel_for(static_cast<int>(pairings.size()), spec_.threads, [&](int i) {
    const GamePairing& p = pairings[i];
    SkirmishModel model = spec_.model;
    for (int side = 0; side < kSideCount; ++side)
      model.controllers[side] =
          decode_side(*p.genomes[side], spec_.composition[side], chromosome_reading(model.world));
    Skirmish skirmish(model, placements[p.scenario]);
    const Outcome outcome = skirmish.run();
    for (int side = 0; side < kSideCount; ++side) {
      const SideObjectives o = objectives_of(outcome, side);
      out[i].objectives[side] = {o.damage_done, o.survival};
    }
  });
}

}  // namespace micro3d
