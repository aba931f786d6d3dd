// Whole 33-unit skirmishes (3 vultures against 30 zealots) on one thread,
// reported as unit-ticks per second: the number that bounds how fast
// evolution can go. Run: build/benchmarks/sim_benchmark
#include <benchmark/benchmark.h>

#include <vector>

#include "base/rng.hpp"
#include "loaders/sim_config.hpp"
#include "sim/chromosome.hpp"
#include "sim/skirmish.hpp"

namespace {

using namespace micro3d;

const SimConfig& config() {
  static const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR);
  return c;
}

// Each iteration runs the same batch of kBatch skirmishes (seeds 1..kBatch,
// placements and controllers drawn from the seed), so every iteration does
// the same work and runs can be compared. The opponent is the baseline.
constexpr std::uint64_t kBatch = 16;

template <typename MakePlayer>
void run_skirmishes(benchmark::State& state, const char* scenario_name, MakePlayer make_player) {
  const SimConfig& c = config();
  const ScenarioSpec& scenario = find_scenario(c, scenario_name);
  SkirmishModel model;
  model.world = c.world;
  model.types = c.units;
  model.controllers[kOpponent] = c.baseline;
  std::uint64_t unit_ticks = 0, skirmishes = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= kBatch; ++seed) {
      model.controllers[kPlayer] = make_player(seed);
      const std::vector<UnitPlacement> units = place_units(scenario, seed);
      Skirmish skirmish(model, units);
      while (!skirmish.finished()) {
        // Living units are counted per tick, so early deaths do not inflate the rate.
        const SkirmishState& s = skirmish.state();
        unit_ticks += static_cast<std::uint64_t>(s.alive_count[0] + s.alive_count[1]);
        skirmish.step();
      }
      benchmark::DoNotOptimize(skirmish.outcome());
      ++skirmishes;
    }
  }
  state.counters["unit_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(unit_ticks), benchmark::Counter::kIsRate);
  state.counters["skirmishes_per_s"] =
      benchmark::Counter(static_cast<double>(skirmishes), benchmark::Counter::kIsRate);
}

ControllerParams random_chromosome(std::uint64_t seed) {
  Rng rng(derive_seed(seed, 99));
  Chromosome c{};
  for (auto& bit : c) bit = static_cast<std::uint8_t>(rng.next() >> 63);
  return decode(c);
}

// Random chromosomes (influence-map targets) against the baseline zealots:
// the mix an evolution run starts from.
void BM_RandomChromosomes(benchmark::State& state, const char* scenario) {
  run_skirmishes(state, scenario, random_chromosome);
}

void BM_BaselineVsBaseline(benchmark::State& state, const char* scenario) {
  run_skirmishes(state, scenario, [](std::uint64_t) { return config().baseline; });
}

BENCHMARK_CAPTURE(BM_RandomChromosomes, clump_vs_clump, "clump-vs-clump")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RandomChromosomes, zealot_cloud, "zealot-cloud")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RandomChromosomes, vulture_cloud, "vulture-cloud")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselineVsBaseline, clump_vs_clump, "clump-vs-clump")
    ->Unit(benchmark::kMillisecond);

// The pair loop alone: one tick's potential fields with every unit alive and
// no movement, isolating the kernel from skirmish length.
void BM_FieldsOnlyTick(benchmark::State& state) {
  const SimConfig& c = config();
  SkirmishModel model;
  model.world = c.world;
  model.world.tick_limit = 1 << 30;
  model.types = c.units;
  model.controllers[kPlayer] = random_chromosome(7);
  model.controllers[kOpponent] = c.baseline;
  // Zero weapon damage keeps all 33 units alive for the whole measurement.
  for (auto& t : model.types) t.damage_per_hit = 0;
  const std::vector<UnitPlacement> units = place_units(find_scenario(c, "random"), 3);
  Skirmish skirmish(model, units);
  std::uint64_t unit_ticks = 0;
  for (auto _ : state) {
    skirmish.step();
    unit_ticks += units.size();
  }
  state.counters["unit_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(unit_ticks), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FieldsOnlyTick);

// One influence-map rebuild over 30 clumped zealots, by radius r (cells).
void BM_InfluenceMapBuild(benchmark::State& state, InfluenceMap::FillPolicy policy) {
  const SimConfig& c = config();
  InfluenceMap map(c.world);
  map.set_fill_policy(policy);
  std::vector<InfluenceSource> sources;
  for (const UnitPlacement& u : place_units(find_scenario(c, "clump-vs-clump"), 5)) {
    if (u.side == kOpponent) sources.push_back({u.position, 0.75, 0.25});
  }
  InfluenceMapParams params{static_cast<int>(state.range(0)), 0.5, 0.5, 0.5, 4.0};
  const Eigen::Vector3d centroid(4000, 5000, 500);
  for (auto _ : state) {
    map.build(sources, params);
    benchmark::DoNotOptimize(map.lowest_cell(centroid));
  }
}
BENCHMARK_CAPTURE(BM_InfluenceMapBuild, cheaper, InfluenceMap::FillPolicy::kCheaper)
    ->DenseRange(0, 8, 1);
BENCHMARK_CAPTURE(BM_InfluenceMapBuild, cells, InfluenceMap::FillPolicy::kCells)
    ->DenseRange(0, 8, 1);
BENCHMARK_CAPTURE(BM_InfluenceMapBuild, prefix_sums, InfluenceMap::FillPolicy::kPrefixSums)
    ->DenseRange(0, 8, 1);

}  // namespace

BENCHMARK_MAIN();
