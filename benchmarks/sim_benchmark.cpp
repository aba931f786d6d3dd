// Whole 33-unit skirmishes (3 vultures against 30 zealots) on one thread,
// reported as unit-ticks per second: the number that bounds how fast
// evolution can go, under configs/ (the shipped default, FastEcslent's
// vertical physics) and under configs/paper-words/ (the 3D-heading law, the
// default until issue 16), whose ratio is what stays comparable between
// machines. Run: build/benchmarks/sim_benchmark
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <vector>

#include "base/rng.hpp"
#include "loaders/sim_config.hpp"
#include "sim/chromosome.hpp"
#include "sim/movement.hpp"
#include "sim/skirmish.hpp"

namespace {

using namespace micro3d;

const SimConfig& config() {
  static const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR);
  return c;
}

// configs/paper-words/: the paper's 3D-heading motion law (docs/MODEL.md,
// "Movement"); configs/ has the altitude-target law.
const SimConfig& paper_words_config() {
  static const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR "/paper-words");
  return c;
}

// Each iteration runs the same batch of kBatch skirmishes (seeds 1..kBatch,
// placements and controllers drawn from the seed), so every iteration does
// the same work and runs can be compared. The opponent is the baseline.
constexpr std::uint64_t kBatch = 16;

// What a batch of whole skirmishes did: living units and the unordered
// pairs among them, summed over the ticks (early deaths do not inflate the
// rates), ticks and skirmishes.
struct SkirmishTally {
  std::uint64_t unit_ticks = 0, pairs = 0, ticks = 0, skirmishes = 0;
};

// c's world and unit types, the baseline as the opponent; the player is set
// by the caller.
SkirmishModel against_baseline(const SimConfig& c) {
  SkirmishModel model;
  model.world = c.world;
  model.types = c.units;
  model.controllers[kOpponent] = c.baseline;
  return model;
}

// Plays seeds 1..seeds of `scenario` (placements and the player from the
// seed) against the baseline, adding to `tally`.
template <typename MakePlayer>
void play_batch(const SimConfig& c, const ScenarioSpec& scenario, std::uint64_t seeds,
                MakePlayer make_player, SkirmishTally& tally) {
  SkirmishModel model = against_baseline(c);
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    model.controllers[kPlayer] = make_player(seed);
    const std::vector<UnitPlacement> units = place_units(scenario, seed);
    Skirmish skirmish(model, units);
    while (!skirmish.finished()) {
      const SkirmishState& s = skirmish.state();
      const auto n = static_cast<std::uint64_t>(s.alive_count[0] + s.alive_count[1]);
      tally.unit_ticks += n;
      tally.pairs += n * (n - 1) / 2;
      ++tally.ticks;
      skirmish.step();
    }
    benchmark::DoNotOptimize(skirmish.outcome());
    ++tally.skirmishes;
  }
}

benchmark::Counter rate(std::uint64_t v) {
  return benchmark::Counter(static_cast<double>(v), benchmark::Counter::kIsRate);
}

template <typename MakePlayer>
void run_skirmishes(benchmark::State& state, const SimConfig& c, const char* scenario_name,
                    MakePlayer make_player) {
  const ScenarioSpec& scenario = find_scenario(c, scenario_name);
  SkirmishTally tally;
  for (auto _ : state) play_batch(c, scenario, kBatch, make_player, tally);
  state.counters["unit_ticks_per_s"] = rate(tally.unit_ticks);
  state.counters["skirmishes_per_s"] = rate(tally.skirmishes);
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
  run_skirmishes(state, config(), scenario, random_chromosome);
}

void BM_BaselineVsBaseline(benchmark::State& state, const char* scenario) {
  run_skirmishes(state, config(), scenario, [](std::uint64_t) { return config().baseline; });
}

// The same skirmishes under configs/paper-words/.
void BM_PaperWordsRandomChromosomes(benchmark::State& state, const char* scenario) {
  run_skirmishes(state, paper_words_config(), scenario, random_chromosome);
}

BENCHMARK_CAPTURE(BM_RandomChromosomes, clump_vs_clump, "clump-vs-clump")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RandomChromosomes, zealot_cloud, "zealot-cloud")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RandomChromosomes, vulture_cloud, "vulture-cloud")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselineVsBaseline, clump_vs_clump, "clump-vs-clump")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperWordsRandomChromosomes, clump_vs_clump, "clump-vs-clump")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperWordsRandomChromosomes, zealot_cloud, "zealot-cloud")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperWordsRandomChromosomes, vulture_cloud, "vulture-cloud")
    ->Unit(benchmark::kMillisecond);

// The statistics stage's skirmishes (random chromosomes on the 'random'
// scenario, seeds 1..64) played whole, by Skirmish::run (which stops once no
// shot can come before the tick limit) or stepped to the limit as
// play_batch does: the same outcomes, so the ratio of the two is the work
// the early stop saves. ticks_stepped_per_skirmish is what was really run.
void BM_StatisticsSkirmishes(benchmark::State& state, bool early_stop) {
  const SimConfig& c = config();
  const ScenarioSpec& scenario = find_scenario(c, "random");
  SkirmishModel model = against_baseline(c);
  constexpr std::uint64_t kSeeds = 64;
  std::uint64_t skirmishes = 0, ticks = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      model.controllers[kPlayer] = random_chromosome(seed);
      const std::vector<UnitPlacement> units = place_units(scenario, seed);
      Skirmish skirmish(model, units);
      if (early_stop) {
        benchmark::DoNotOptimize(skirmish.run());
      } else {
        while (!skirmish.finished()) skirmish.step();
        benchmark::DoNotOptimize(skirmish.outcome());
      }
      ticks += static_cast<std::uint64_t>(skirmish.state().tick);
      ++skirmishes;
    }
  }
  state.counters["skirmishes_per_s"] = rate(skirmishes);
  state.counters["ticks_stepped_per_skirmish"] =
      static_cast<double>(ticks) / static_cast<double>(skirmishes);
}
BENCHMARK_CAPTURE(BM_StatisticsSkirmishes, run, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StatisticsSkirmishes, stepped, false)->Unit(benchmark::kMillisecond);

// Issue 19, the cost as the work grows: training scenario 1 (clump-vs-clump,
// as shipped in configs/scenarios.yaml) with its two counts multiplied (3 v 30,
// 10 v 100, 30 v 300), centres and radii unchanged, so the first contact is
// at the same place and time and only the crowd grows. Random chromosomes
// against the baseline, whole skirmishes (up to the shipped 3000-tick limit),
// the same seeds 1..range(1) at every size. A tick with n living units visits
// n (n - 1) / 2 unordered pairs (friends of each side and enemies, each pair
// once for both directions); the pair counter sums that over the ticks.
void BM_SkirmishScaling(benchmark::State& state) {
  const SimConfig& c = config();
  const int vultures = static_cast<int>(state.range(0));
  const auto seeds = static_cast<std::uint64_t>(state.range(1));
  ScenarioSpec scenario = find_scenario(c, "clump-vs-clump");
  for (GroupSpec& g : scenario.groups) g.count = g.side == kPlayer ? vultures : 10 * vultures;
  SkirmishTally t;
  for (auto _ : state) play_batch(c, scenario, seeds, random_chromosome, t);
  state.counters["unit_ticks_per_s"] = rate(t.unit_ticks);
  state.counters["pairs_per_s"] = rate(t.pairs);
  // Seconds per pair (printed with an SI prefix: "2.5n" is 2.5 ns).
  state.counters["s_per_pair"] = benchmark::Counter(
      static_cast<double>(t.pairs), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["skirmishes_per_s"] = rate(t.skirmishes);
  // Per skirmish and per tick (not rates): what the work was.
  state.counters["ticks_per_skirmish"] =
      static_cast<double>(t.ticks) / static_cast<double>(t.skirmishes);
  state.counters["living_per_tick"] =
      static_cast<double>(t.unit_ticks) / static_cast<double>(t.ticks);
}
BENCHMARK(BM_SkirmishScaling)
    ->Args({3, 16})
    ->Args({10, 16})
    ->Args({30, 16})
    ->ArgNames({"vultures", "seeds"})
    ->Unit(benchmark::kMillisecond);

// The pair loop alone: one tick's potential fields with every unit alive and
// no movement, isolating the kernel from skirmish length.
void BM_FieldsOnlyTick(benchmark::State& state) {
  const SimConfig& c = config();
  SkirmishModel model = against_baseline(c);
  model.world.tick_limit = 1 << 30;
  model.controllers[kPlayer] = random_chromosome(7);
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

// The friend pair loop alone on one block of n units (a zealot clump of the
// random scenario's size, the same placements in every benchmark) under
// `own`'s friend law, or `law` when given: nanoseconds per pair, the figure
// the sqrt and division per pair bound from below.
void friend_pairs(benchmark::State& state, const ControllerParams& own,
                  std::optional<PairLaw> law = std::nullopt) {
  const int n = static_cast<int>(state.range(0));
  Rng rng(derive_seed(5, 7));
  auto uniform = [&] { return static_cast<double>(rng.next() >> 11) * 0x1.0p-53; };
  FieldBlock block;
  block.reserve(n);
  for (int k = 0; k < n; ++k)
    block.push(k, 5000 + 1000 * uniform(), 5000 + 1000 * uniform(), 500 + 400 * uniform(),
               uniform(), uniform());
  block.seal(own);
  const PairLaw used =
      law.value_or(PairLaw{own.fields[kFriendDistanceAttract], own.fields[kFriendDistanceRepel]});
  std::uint64_t pairs = 0;
  for (auto _ : state) {
    accumulate_friend_pairs(block, used);
    benchmark::DoNotOptimize(block.fx.data());
    pairs += static_cast<std::uint64_t>(n) * (n - 1) / 2;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
}
// A random chromosome's block (every felt term on).
void BM_FriendPairs(benchmark::State& state) {
  friend_pairs(state, random_chromosome(11));
}
// The same with the law's exponents replaced by two of FastEcslent's decoder
// (-7 + 0.9375 k for k = 8 and 5: 0.5 and -2.3125), a std::pow a lane, as
// the zealots of the screen's decoder cells have.
void BM_FriendPairsFractional(benchmark::State& state) {
  const ControllerParams own = random_chromosome(11);
  PairLaw law{own.fields[kFriendDistanceAttract], own.fields[kFriendDistanceRepel]};
  law.attract = {law.attract.c == 0 ? 1.0 : law.attract.c, -7 + 0.9375 * 8};
  law.repel = {law.repel.c == 0 ? 1.0 : law.repel.c, -7 + 0.9375 * 5};
  friend_pairs(state, own, law);
}
// The baseline's zealots: its law, and no felt terms (the baseline has no
// health or cooldown field), the block most skirmishes spend their pair time
// in.
void BM_BaselineFriendPairs(benchmark::State& state) {
  friend_pairs(state, config().baseline);
}
BENCHMARK(BM_FriendPairs)->Arg(30)->Arg(100)->Arg(300);
BENCHMARK(BM_BaselineFriendPairs)->Arg(30)->Arg(300);
BENCHMARK(BM_FriendPairsFractional)->Arg(30)->Arg(300);

// Movement alone: 33 units (a vulture, then zealots, alternately) steered by
// fields that swing by up to 90 degrees a tick, so that some units snap to
// the field and others turn at the limit, as in a skirmish's melee; the
// fields repeat every 64 ticks. Under configs/ the altitude-target law runs
// on lanes; under configs/paper-words/ the paper's 3D-heading laws.
void BM_SteerAll(benchmark::State& state, const SimConfig& (*profile)()) {
  const SimConfig& c = profile();
  constexpr int kUnits = 33, kTicks = 64;
  WorldSpec world = c.world;
  std::vector<MotionLimits> limits(kUnits);
  SkirmishState s;
  s.unit_count = kUnits;
  for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed})
    v->assign(kUnits, 0.0);
  s.alive.assign(kUnits, 1);
  s.alive_count = {3, 30};
  Rng rng(5);
  for (int i = 0; i < kUnits; ++i) {
    const UnitType& t = c.units[i % c.units.size()];
    const double turn = t.turn_rate * world.dt;
    limits[i] = {
        t.max_speed, t.acceleration * world.dt, std::cos(turn), std::sin(turn), t.climb_rate, turn};
    s.px[i] = rng.uniform(4000, 6000), s.py[i] = rng.uniform(4000, 6000),
    s.pz[i] = rng.uniform(100, 900);
    s.hx[i] = 1;
  }
  MotionTable table;
  table.assign(limits);
  std::vector<std::vector<double>> fx(kTicks), fy(kTicks), fz(kTicks);
  double angle[kUnits] = {};
  for (int t = 0; t < kTicks; ++t) {
    fx[t].resize(kUnits), fy[t].resize(kUnits), fz[t].resize(kUnits);
    for (int i = 0; i < kUnits; ++i) {
      angle[i] += rng.uniform(-1.5707963267948966, 1.5707963267948966);
      fx[t][i] = std::cos(angle[i]), fy[t][i] = std::sin(angle[i]);
      fz[t][i] = rng.uniform(-0.2, 0.2);
    }
  }
  std::uint64_t unit_ticks = 0;
  int t = 0;
  for (auto _ : state) {
    steer_and_move_all(s, table, fx[t], fy[t], fz[t], world);
    t = (t + 1) % kTicks;
    unit_ticks += kUnits;
  }
  benchmark::DoNotOptimize(s.px.data());
  state.counters["unit_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(unit_ticks), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_SteerAll, default, config);
BENCHMARK_CAPTURE(BM_SteerAll, paper_words, paper_words_config);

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
