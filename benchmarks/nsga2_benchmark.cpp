// NSGA-II's own work per generation (sorting, crowding, selection, variation;
// the problem is nearly free) at large populations, evaluations per second
// of the paper's problem on all cores, and skirmishes per second against the
// population size (issue 19).
// Run: build/benchmarks/nsga2_benchmark
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>

#include "micro/experiment_setup.hpp"
#include "micro/micro_problem.hpp"
#include "nsga2/nsga2.hpp"
#include "nsga2/parallel.hpp"
#include "sim/chromosome.hpp"

namespace {

using namespace micro3d;

// Two objectives read off 20 bits each of a 226-bit genome: costs almost
// nothing and, like game outcomes, produces ties.
class NearlyFreeProblem : public Problem {
 public:
  int genome_bits() const override { return kChromosomeBits; }
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"a", "b"}; }
  std::vector<double> reference_point() const override { return {0, 0}; }
  void evaluate(std::span<const Genome> genomes, int, std::span<double> out) override {
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      unsigned a = 0, b = 0;
      for (int k = 0; k < 20; ++k) a = 2 * a + genomes[i][k], b = 2 * b + genomes[i][100 + k];
      out[2 * i] = a / double(1 << 20);
      out[2 * i + 1] = 1 - out[2 * i] * (b / double(1 << 20));
    }
  }
};

// range(1): 1 with the evaluation cache (as evolve runs), 0 without.
void BM_Nsga2GenerationOwnWork(benchmark::State& state) {
  NearlyFreeProblem problem;
  Nsga2 ga(problem, {static_cast<int>(state.range(0)), 0.9, 0.05, state.range(1) != 0}, 1);
  ga.initialize();
  for (auto _ : state) ga.advance();
  state.counters["generations_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Nsga2GenerationOwnWork)
    ->ArgsProduct({{50, 100, 1000, 10000}, {0, 1}})
    ->ArgNames({"population", "cache"})
    ->Unit(benchmark::kMillisecond);

// The paper's problem: 50 random genomes on the three training scenarios
// against the baseline zealots, 3000-tick limit, all cores.
void BM_PaperEvaluations(benchmark::State& state) {
  const SimConfig sim = load_sim_config(MICRO3D_CONFIG_DIR);
  const ExperimentSpec e = load_experiment(MICRO3D_CONFIG_DIR "/experiments/paper-vultures.yaml");
  MicroProblem problem(make_problem_spec(sim, e, 1, static_cast<int>(state.range(0))));
  Rng rng(5);
  std::vector<Genome> genomes(50, Genome(kChromosomeBits));
  std::vector<double> out(100);
  std::uint64_t evaluations = 0;
  for (auto _ : state) {
    for (auto& g : genomes)
      for (auto& bit : g) bit = static_cast<std::uint8_t>(rng.next() >> 63);
    problem.evaluate(genomes, 0, out);
    evaluations += genomes.size();
  }
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperEvaluations)
    ->Arg(1)
    ->Arg(default_thread_count())
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Issue 19: skirmishes per second against the population, on one thread and
// two. Each evaluate() call starts its threads and ends when its last
// skirmish does, so a small population pays the start-up and the tail (one
// long skirmish left on one thread). The genomes are drawn once, from one
// stream, so population P's genomes are the first P of the largest; every
// iteration plays the same 3 P skirmishes (the paper's three training
// scenarios against the baseline zealots, 3000-tick limit, generation 0's
// placements).
//
// On a machine whose cores are shared, wall-clock time cannot show what two
// threads gain, so two counters do not depend on the load:
// - skirmishes_per_cpu_s: skirmishes per second of the whole process's CPU
//   time (every thread), which falls if threading costs work;
// - tail_efficiency (threads > 1): each skirmish is timed alone beforehand
//   (its thread's CPU time) and parallel_for's schedule is replayed on those
//   times (the next task goes to the first thread free, in task order); the
//   total work over threads x the replayed finish time, 1 when no thread
//   waits for the last skirmish.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The finish time of parallel_for's schedule of `tasks` (durations, in task
// order) on `threads` threads, over the total work divided by `threads`.
double tail_efficiency(const std::vector<double>& tasks, int threads) {
  std::vector<double> free_at(threads, 0.0);
  double total = 0;
  for (const double t : tasks) {
    *std::min_element(free_at.begin(), free_at.end()) += t;
    total += t;
  }
  return total / (threads * *std::max_element(free_at.begin(), free_at.end()));
}

void BM_EvaluateByPopulation(benchmark::State& state) {
  const int population = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const SimConfig sim = load_sim_config(MICRO3D_CONFIG_DIR);
  const ExperimentSpec e = load_experiment(MICRO3D_CONFIG_DIR "/experiments/paper-vultures.yaml");
  MicroProblem problem(make_problem_spec(sim, e, 1, threads));
  Rng rng(5);
  std::vector<Genome> genomes(population, Genome(problem.genome_bits()));
  for (auto& g : genomes)
    for (auto& bit : g) bit = static_cast<std::uint8_t>(rng.next() >> 63);
  const std::size_t scenarios = problem.spec().scenarios.size();
  if (threads > 1) {
    const std::vector<std::vector<UnitPlacement>> placed = problem.placements(0);
    std::vector<double> durations;
    for (std::size_t t = 0; t < genomes.size() * scenarios; ++t) {
      const double start = thread_cpu_seconds();
      benchmark::DoNotOptimize(problem.play(genomes[t / scenarios], placed[t % scenarios]));
      durations.push_back(thread_cpu_seconds() - start);
    }
    state.counters["tail_efficiency"] = tail_efficiency(durations, threads);
  }
  std::vector<double> out(2 * genomes.size());
  std::uint64_t skirmishes = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double start = process_cpu_seconds();
    problem.evaluate(genomes, 0, out);
    cpu += process_cpu_seconds() - start;
    benchmark::DoNotOptimize(out.data());
    skirmishes += genomes.size() * scenarios;
  }
  state.counters["skirmishes_per_s"] =
      benchmark::Counter(static_cast<double>(skirmishes), benchmark::Counter::kIsRate);
  state.counters["skirmishes_per_cpu_s"] = static_cast<double>(skirmishes) / cpu;
}
BENCHMARK(BM_EvaluateByPopulation)
    ->ArgsProduct({{10, 50, 200, 1000}, {1, 2}})
    ->ArgNames({"population", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
