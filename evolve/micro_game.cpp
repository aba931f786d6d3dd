#include "evolve/micro_game.hpp"

#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "evolve/parallel.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

// The micro problem's placement streams (evolve/micro_problem.cpp).
constexpr std::uint64_t kPlacementStreams = 1000;

std::string type_list(const std::vector<int>& types, const UnitCatalog& catalog) {
  std::string s;
  for (int t : types) {
    s += s.empty() ? "" : " + ";
    s += t >= 0 && t < static_cast<int>(catalog.size()) ? catalog[t].name : std::to_string(t);
  }
  return s.empty() ? "no units" : s;
}

}  // namespace

std::array<std::vector<int>, kSideCount> shared_compositions(
    const std::vector<ScenarioSpec>& scenarios, const UnitCatalog& catalog,
    const std::string& file) {
  std::array<std::vector<int>, kSideCount> first;
  if (scenarios.empty()) throw InputError(file + ": no training scenarios");
  for (int side = 0; side < kSideCount; ++side) {
    first[side] = side_composition(scenarios.front(), side).types;
    if (first[side].empty())
      throw InputError(file + ": scenario '" + scenarios.front().name + "' has no units on side " +
                       std::to_string(side));
  }
  for (const ScenarioSpec& s : scenarios) {
    for (int side = 0; side < kSideCount; ++side) {
      const std::vector<int> types = side_composition(s, side).types;
      if (types != first[side])
        throw InputError(file + ": scenario '" + s.name + "' gives the " +
                         (side == kPlayer ? "player" : "opponent") + " side the unit types " +
                         type_list(types, catalog) + ", scenario '" + scenarios.front().name +
                         "' " + type_list(first[side], catalog) +
                         "; a co-evolved side needs the same composition in every scenario");
    }
  }
  return first;
}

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
      model.controllers[side] = decode_side(*p.genomes[side], spec_.composition[side]);
    Skirmish skirmish(model, placements[p.scenario]);
    const Outcome outcome = skirmish.run();
    for (int side = 0; side < kSideCount; ++side) {
      const SideObjectives o = objectives_of(outcome, side);
      out[i].objectives[side] = {o.damage_done, o.survival};
    }
  });
}

}  // namespace micro3d
