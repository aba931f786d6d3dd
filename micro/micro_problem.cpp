#include "micro/micro_problem.hpp"

#include "base/rng.hpp"
#include "nsga2/parallel.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

// Stream indices below this are reserved for the algorithm's own generators.
constexpr std::uint64_t kPlacementStreams = 1000;

}  // namespace

MicroProblem::MicroProblem(MicroProblemSpec spec) : spec_(std::move(spec)) {}

int MicroProblem::genome_bits() const {
  return chromosome_bits(std::max<int>(1, static_cast<int>(spec_.composition.size())));
}

std::uint64_t MicroProblem::evaluation_epoch(int generation) const {
  return spec_.redraw_placements ? static_cast<std::uint64_t>(generation) : 0;
}

std::uint64_t MicroProblem::placement_seed(int index, int generation) const {
  const std::uint64_t epoch = evaluation_epoch(generation);
  return derive_seed(spec_.seed, kPlacementStreams + epoch * spec_.scenarios.size() + index);
}

std::vector<std::vector<UnitPlacement>> MicroProblem::placements(int generation) const {
  const int scenarios = static_cast<int>(spec_.scenarios.size());
  std::vector<std::vector<UnitPlacement>> placements(scenarios);
  for (int s = 0; s < scenarios; ++s)
    placements[s] = place_units(spec_.scenarios[s], placement_seed(s, generation));
  return placements;
}

SideObjectives MicroProblem::play(const Genome& genome,
                                  const std::vector<UnitPlacement>& placement) const {
  SkirmishModel model = spec_.model;
  model.controllers[spec_.evolving_side] =
      decode_side(genome, spec_.composition, chromosome_reading(model.world));
  Skirmish skirmish(model, placement);
  return objectives_of(skirmish.run(), spec_.evolving_side);
}

void MicroProblem::mean_objectives(std::span<const SideObjectives> skirmishes, int scenarios,
                                   std::span<double> out) {
  for (std::size_t g = 0; g < out.size() / 2; ++g) {
    double dd = 0, sv = 0;
    for (int s = 0; s < scenarios; ++s)
      dd += skirmishes[g * scenarios + s].damage_done, sv += skirmishes[g * scenarios + s].survival;
    out[2 * g] = dd / scenarios;
    out[2 * g + 1] = sv / scenarios;
  }
}

void MicroProblem::evaluate(std::span<const Genome> genomes, int generation,
                            std::span<double> out) {
  const int scenarios = static_cast<int>(spec_.scenarios.size());
  const std::vector<std::vector<UnitPlacement>> placed = placements(generation);
  // One task per (genome, scenario): better balance than per genome.
  const int tasks = static_cast<int>(genomes.size()) * scenarios;
  std::vector<SideObjectives> results(tasks);
  parallel_for(tasks, spec_.threads,
               [&](int t) { results[t] = play(genomes[t / scenarios], placed[t % scenarios]); });
  mean_objectives(results, scenarios, out);
}

}  // namespace micro3d
