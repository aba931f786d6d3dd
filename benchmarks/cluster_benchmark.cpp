// Master/worker evaluation (docs/PERFORMANCE.md, "Cluster"): evaluations per
// second of the paper's problem through this process's back-end, and the
// cost of a packet's round trip. Run it plainly for one process, and under
// mpirun for rank 0 and N-1 workers (rank 0 runs the benchmarks, the other
// ranks serve, exactly as `micro3d evolve` under mpirun):
//   build/benchmarks/cluster_benchmark --benchmark_filter=Evaluations
//   mpirun -np 3 build/benchmarks/cluster_benchmark --threads 1
// Counters: evaluations_per_s (genomes over the three training scenarios);
// for the round trip (needs workers of one thread), the wall time at rank 0
// less the worker's time in skirmishes (us), and the bytes each way.
#include <benchmark/benchmark.h>

#include <time.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "cluster/cluster_backend.hpp"
#include "cluster/micro_recipe.hpp"
#include "cluster/session.hpp"
#include "cluster/worker.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "sim/chromosome.hpp"

namespace {

using namespace micro3d;

cluster::Session* session = nullptr;
int threads = 1;

const SimConfig& sim() {
  static const SimConfig c = load_sim_config(MICRO3D_CONFIG_DIR);
  return c;
}

MicroProblemSpec paper_spec() {
  const ExperimentSpec e = load_experiment(MICRO3D_CONFIG_DIR "/experiments/paper-vultures.yaml");
  return make_problem_spec(sim(), e, 1, threads);
}

// 48 fresh random genomes per iteration (the cache never helps), scored on
// the paper's three training scenarios against the baseline zealots.
void BM_Evaluations(benchmark::State& state) {
  const std::unique_ptr<MicroProblem> problem = make_micro_problem(sim(), paper_spec());
  std::uint64_t seed = 1, evaluations = 0;
  std::vector<double> out(2 * 48);
  for (auto _ : state) {
    const std::vector<Genome> genomes = random_genomes(48, kChromosomeBits, seed++);
    problem->evaluate(genomes, 0, out);
    evaluations += genomes.size();
  }
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
  state.counters["skirmish_threads"] = evaluation_parallelism(threads);
}
BENCHMARK(BM_Evaluations)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(20);

// A round trip: one packet of range(0) skirmishes (zealot-cloud, the
// shortest scenario) to the first worker, run with one thread, alone in
// flight; rank 0's wall time from sending it to the last result, less the
// skirmishes' time on the worker, is the packet's trip out and the last
// result's trip back, with their encoding and decoding.
void BM_PacketRoundTrip(benchmark::State& state) {
  cluster::ClusterBackend* backend = session ? session->backend() : nullptr;
  if (!backend || threads != 1) {
    state.SkipWithError("needs workers of one thread: mpirun -np 2 ... --threads 1");
    return;
  }
  const int tasks = static_cast<int>(state.range(0));
  cluster::Dispatcher& dispatcher = backend->dispatcher();
  const std::uint32_t recipe = dispatcher.define(cluster::RecipeKind::kProblem,
                                                 cluster::problem_recipe(sim(), paper_spec()));
  ::setenv("MICRO3D_MPI_PACKET", std::to_string(tasks).c_str(), 1);
  std::uint64_t seed = 100;
  double overhead = 0, sent = 0, received = 0, best = 1e300;
  std::int64_t trips = 0;
  for (auto _ : state) {
    const std::vector<Genome> g = random_genomes(tasks, kChromosomeBits, seed++);
    std::vector<double> out(2 * g.size());
    cluster::BatchStats stats;
    const auto start = std::chrono::steady_clock::now();
    dispatcher.run(
        recipe, 0, tasks, [&](int t, cluster::ByteWriter& w) { w.u32(1), w.genome(g[t]); }, 2, out,
        {}, &stats);
    const double wall =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    const double work = std::accumulate(stats.task_micros.begin(), stats.task_micros.end(), 0.0);
    overhead += wall - work, sent += stats.bytes_sent, received += stats.bytes_received, ++trips;
    best = std::min(best, wall - work);
  }
  ::unsetenv("MICRO3D_MPI_PACKET");
  dispatcher.forget(recipe);
  state.counters["round_trip_us"] = overhead / trips;
  // The least of the iterations: the trip when neither rank was
  // descheduled (this machine is shared and loaded).
  state.counters["best_round_trip_us"] = best;
  state.counters["bytes_out"] = sent / trips;
  state.counters["bytes_back"] = received / trips;
}
BENCHMARK(BM_PacketRoundTrip)
    ->Arg(1)
    ->Arg(8)
    ->Arg(32)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(10);

// Rank 0's cost per message (the scaling model's `--master-us`): a batch of
// 4096 one-tick skirmishes, which a worker plays in microseconds, so result
// messages reach rank 0 about as fast as the protocol can move them. Rank
// 0's process CPU time per result message (receiving, decoding, refilling
// the worker: everything it does per message, MPI's share included), its
// in-dispatcher handling time alone, and the share of its wall time it was
// on a core (near 1: the CPU figure is the saturated cost; lower: it also
// holds the polls of an idle rank 0, so it is an upper bound).
void BM_MasterPerMessage(benchmark::State& state) {
  cluster::ClusterBackend* backend = session ? session->backend() : nullptr;
  if (!backend) {
    state.SkipWithError("needs workers: mpirun -np 2 ...");
    return;
  }
  ExperimentSpec e = load_experiment(MICRO3D_CONFIG_DIR "/experiments/paper-vultures.yaml");
  e.tick_limit = 1;
  cluster::Dispatcher& dispatcher = backend->dispatcher();
  const std::uint32_t recipe =
      dispatcher.define(cluster::RecipeKind::kProblem,
                        cluster::problem_recipe(sim(), make_problem_spec(sim(), e, 1, threads)));
  constexpr int kTasks = 4096;
  const std::vector<Genome> g = random_genomes(64, kChromosomeBits, 5);
  std::vector<double> out(2 * kTasks);
  double cpu_us = 0, wall_us = 0, handling_us = 0, messages = 0, results = 0;
  auto cpu_now = [] {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
  };
  for (auto _ : state) {
    cluster::BatchStats stats;
    const double cpu0 = cpu_now();
    const auto start = std::chrono::steady_clock::now();
    dispatcher.run(
        recipe, 0, kTasks,
        [&](int t, cluster::ByteWriter& w) { w.u32(t % 3), w.genome(g[t % g.size()]); }, 2, out, {},
        &stats);
    wall_us +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    cpu_us += cpu_now() - cpu0;
    handling_us += stats.handling_us, messages += stats.result_messages, results += kTasks;
  }
  dispatcher.forget(recipe);
  state.counters["cpu_us_per_message"] = cpu_us / messages;
  state.counters["handling_us_per_message"] = handling_us / messages;
  state.counters["results_per_message"] = results / messages;
  state.counters["wall_us_per_message"] = wall_us / messages;
  state.counters["rank0_busy"] = cpu_us / wall_us;
}
BENCHMARK(BM_MasterPerMessage)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5);

// The spread of skirmish lengths (for the generation barrier of the
// scaling model): every skirmish of 200 random genomes on the training
// scenarios, timed on one thread.
void BM_SkirmishSpread(benchmark::State& state) {
  const MicroProblem problem(paper_spec());
  const auto placed = problem.placements(0);
  std::vector<double> micros;
  for (auto _ : state) {
    micros.clear();
    for (const Genome& g : random_genomes(200, kChromosomeBits, 77))
      for (const auto& p : placed) {
        const auto start = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(problem.play(g, p));
        micros.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count());
      }
  }
  std::sort(micros.begin(), micros.end());
  const double mean = std::accumulate(micros.begin(), micros.end(), 0.0) / micros.size();
  double var = 0;
  for (double m : micros) var += (m - mean) * (m - mean);
  state.counters["mean_us"] = mean;
  state.counters["sd_us"] = std::sqrt(var / (micros.size() - 1));
  state.counters["max_us"] = micros.back();
  state.counters["p99_us"] = micros[micros.size() * 99 / 100];
  state.counters["median_us"] = micros[micros.size() / 2];
}
BENCHMARK(BM_SkirmishSpread)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  cluster::Session s(argc, argv);
  if (s.worker()) return s.serve();
  session = &s;
  threads = cluster::worker_threads(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return s.finish(0);
}
