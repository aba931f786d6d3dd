// Writing and reading replays of a long paper skirmish (the kiting
// controller against the baseline on vulture-cloud, seed 2: 1885 ticks, 33
// units), in unit-ticks per second, and the cost recording adds to a
// skirmish. Run: build/benchmarks/replay_benchmark
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "loaders/sim_config.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "replays/behaviour.hpp"
#include "replays/replay_reader.hpp"
#include "replays/replay_writer.hpp"

namespace {

using namespace micro3d;

const SimConfig& config() {
  static const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR);
  return c;
}

SkirmishSetup kiting_setup() {
  const SimConfig& c = config();
  return setup_from_config(c, "vulture-cloud", 2, 0,
                           {params_source(c.dir + "/controllers/kiting.yaml"), baseline_source(c)});
}

std::string scratch(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string("micro3d_bench_") + std::to_string(::getpid()) + name))
      .string();
}

// The replay once, in memory, for the write and read benchmarks.
const replay::Replay& recorded() {
  static const replay::Replay r = [] {
    const std::string path = scratch("_source.m3r");
    const SkirmishSetup setup = kiting_setup();
    const PreparedSkirmish p = prepare(setup, "bench");
    ReplayRecorder recorder(path, metadata_of(setup));
    run_skirmish(p.model, p.scenario, p.seed, &recorder);
    replay::Replay loaded = replay::load_replay(path);
    std::filesystem::remove(path);
    return loaded;
  }();
  return r;
}

double unit_ticks(const replay::Replay& r) {
  return static_cast<double>(r.frames.size()) * r.meta.units.size();
}

void BM_Write(benchmark::State& state) {
  const replay::Replay& r = recorded();
  const std::string path = scratch("_write.m3r");
  for (auto _ : state) replay::save_replay(path, r);
  state.counters["unit_ticks/s"] =
      benchmark::Counter(unit_ticks(r) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["bytes/unit_tick"] = std::filesystem::file_size(path) / unit_ticks(r);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Write)->Unit(benchmark::kMillisecond);

void BM_Read(benchmark::State& state) {
  const replay::Replay& r = recorded();
  const std::string path = scratch("_read.m3r");
  replay::save_replay(path, r);
  for (auto _ : state) benchmark::DoNotOptimize(replay::load_replay(path));
  state.counters["unit_ticks/s"] =
      benchmark::Counter(unit_ticks(r) * state.iterations(), benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Read)->Unit(benchmark::kMillisecond);

void BM_Behaviour(benchmark::State& state) {
  const replay::Replay& r = recorded();
  for (auto _ : state) benchmark::DoNotOptimize(replay::analyse_behaviour(r));
  state.counters["unit_ticks/s"] =
      benchmark::Counter(unit_ticks(r) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Behaviour)->Unit(benchmark::kMillisecond);

// The same skirmish with and without the recorder (arg 1: recording).
void BM_Skirmish(benchmark::State& state) {
  const SkirmishSetup setup = kiting_setup();
  const PreparedSkirmish p = prepare(setup, "bench");
  const std::string path = scratch("_skirmish.m3r");
  for (auto _ : state) {
    if (state.range(0)) {
      ReplayRecorder recorder(path, metadata_of(setup));
      benchmark::DoNotOptimize(run_skirmish(p.model, p.scenario, p.seed, &recorder));
    } else {
      benchmark::DoNotOptimize(run_skirmish(p.model, p.scenario, p.seed));
    }
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_Skirmish)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
