// The scaling model of docs/PERFORMANCE.md, "Cluster": measures the length
// of every skirmish of a population on the paper problem (one thread, this
// machine), then simulates master/worker evaluation of a generation on N
// nodes of 32 cores with the dispatcher's own packet rule
// (cluster/packet_plan.hpp: workers topped up as each result returns), the
// measured round-trip cost, rank 0's cost per message, and an order of the
// tasks, and prints the
// efficiency: the skirmishes' CPU time over cores x the generation's wall
// time. Not a Google Benchmark (it times nothing it reports but the
// skirmishes, which are its input).
//   build/benchmarks/cluster_model [--population gen-074.csv] [--random N]
//       [--round-trip-us 120] [--master-us 15] [--serial-ms 1.8] [--generations 20]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <numeric>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cluster/packet_plan.hpp"
#include "micro/experiment_setup.hpp"
#include "micro/micro_problem.hpp"
#include "rundir/run_directory.hpp"
#include "sim/chromosome.hpp"

namespace {

using namespace micro3d;

struct Skirmishes {
  int scenarios = 3;
  std::vector<double> micros;  // genome g's scenario s at g * scenarios + s
};

Skirmishes measure(const std::vector<Genome>& genomes) {
  const SimConfig sim = load_sim_config(MICRO3D_CONFIG_DIR);
  const ExperimentSpec e = load_experiment(MICRO3D_CONFIG_DIR "/experiments/paper-vultures.yaml");
  const MicroProblem problem(make_problem_spec(sim, e, 1, 1));
  const auto placed = problem.placements(0);
  Skirmishes s;
  s.scenarios = static_cast<int>(placed.size());
  for (const Genome& g : genomes)
    for (const auto& p : placed) {
      const auto start = std::chrono::steady_clock::now();
      const SideObjectives o = problem.play(g, p);
      (void)o;
      s.micros.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
              .count());
    }
  return s;
}

enum class Order { kNatural, kScenarioLongestFirst, kOracle };

struct Policy {
  const char* name;
  int fixed_packet;  // 0: the guided rule
  Order order;
};

struct Costs {
  double round_trip_us;  // one packet there and back, less the skirmishes
  double master_us;      // rank 0's own time per message it sends or receives
  double serial_ms;      // rank 0's serial work per generation (NSGA-II)
};

// One generation: tasks of `d` (microseconds, with scenario labels) on
// `nodes` workers of `threads` threads; returns its wall time (us).
double simulate(const std::vector<double>& d, const std::vector<int>& scenario,
                const std::vector<double>& scenario_mean, int nodes, int threads,
                const Policy& policy, const Costs& c) {
  const int n = static_cast<int>(d.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (policy.order == Order::kScenarioLongestFirst)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return scenario_mean[scenario[a]] > scenario_mean[scenario[b]];
    });
  if (policy.order == Order::kOracle)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] > d[b]; });
  const double one_way = c.round_trip_us / 2;
  struct Event {
    double t;
    int kind;  // 0: packet arrives at a worker, 1: a thread frees, 2: result at rank 0
    int worker, packet;
    bool operator>(const Event& o) const { return t > o.t; }
  };
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> events;
  struct Packet {
    std::vector<int> tasks;
    int left = 0;
  };
  std::vector<Packet> packets;
  std::vector<std::deque<std::pair<int, int>>> queue(nodes);  // (packet, task)
  std::vector<int> idle(nodes, threads), held(nodes, 0);
  int next = 0;
  double master_free = 0;
  const int total = nodes * threads;
  // As Dispatcher::run: top worker w up, rank 0 busy master_us per packet sent.
  auto feed = [&](int w, double t) {
    for (int k;
         (k = cluster::packet_size(n - next, threads, total, held[w], policy.fixed_packet)) > 0;) {
      Packet p;
      for (int j = 0; j < k; ++j) p.tasks.push_back(order[next++]);
      p.left = k;
      held[w] += k;
      packets.push_back(p);
      master_free = std::max(master_free, t) + c.master_us;
      events.push({master_free + one_way, 0, w, static_cast<int>(packets.size()) - 1});
    }
  };
  auto start_tasks = [&](int w, double t) {
    while (idle[w] > 0 && !queue[w].empty()) {
      const auto [p, task] = queue[w].front();
      queue[w].pop_front();
      --idle[w];
      events.push({t + d[task], 1, w, p});
    }
  };
  for (int w = 0; w < nodes; ++w) feed(w, 0);
  double end = 0;
  while (!events.empty()) {
    const Event e = events.top();
    events.pop();
    if (e.kind == 0) {
      for (int task : packets[e.packet].tasks) queue[e.worker].push_back({e.packet, task});
      start_tasks(e.worker, e.t);
    } else if (e.kind == 1) {
      // Each result travels alone (the worker may join those that finish
      // together: fewer messages than modelled).
      ++idle[e.worker];
      events.push({e.t + one_way, 2, e.worker, e.packet});
      start_tasks(e.worker, e.t);
    } else {
      master_free = std::max(master_free, e.t) + c.master_us;
      --held[e.worker];
      end = std::max(end, master_free);
      feed(e.worker, master_free);
    }
  }
  return end + 1000 * c.serial_ms;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The cluster scaling model (docs/PERFORMANCE.md, \"Cluster\"): times every skirmish of "
      "a population here, then simulates a generation's master/worker evaluation on 1 to 32 "
      "nodes of 32 cores and prints the efficiency.",
      "cluster_model"};
  std::string population;
  int random = -1, generations = 20;
  Costs costs{120, 15, 1.8};
  app.add_option("--population", population, "a run's population CSV (population/gen-NNN.csv)")
      ->check(CLI::ExistingFile);
  app.add_option("--random", random,
                 "random chromosomes besides (default: 200 without --population)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--round-trip-us", costs.round_trip_us, "a message's round trip, us")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--master-us", costs.master_us, "rank 0's time per message sent or received, us")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--serial-ms", costs.serial_ms, "rank 0's serial work per generation, ms")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--generations", generations, "generations drawn per point")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
  }
  if (random < 0) random = population.empty() ? 200 : 0;
  std::vector<Genome> genomes;
  try {
    if (!population.empty())
      for (const Individual& i : read_population_csv(population, {"damage_done", "survival"}))
        genomes.push_back(i.genome);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cluster_model: %s\n", e.what());
    return 2;
  }
  if (genomes.empty() && random == 0) {
    std::fprintf(stderr, "cluster_model: no genomes (give --population or --random N > 0)\n");
    return 2;
  }
  for (const Genome& g : random_genomes(random, kChromosomeBits, 77)) genomes.push_back(g);
  const Skirmishes s = measure(genomes);

  // The measured spread.
  std::vector<double> sorted = s.micros;
  std::sort(sorted.begin(), sorted.end());
  const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
  double var = 0;
  for (double m : sorted) var += (m - mean) * (m - mean);
  std::printf(
      "%zu skirmishes (%zu genomes x %d scenarios): mean %.0f us, sd %.0f, median %.0f, "
      "p90 %.0f, p99 %.0f, max %.0f\n",
      sorted.size(), genomes.size(), s.scenarios, mean, std::sqrt(var / (sorted.size() - 1)),
      sorted[sorted.size() / 2], sorted[sorted.size() * 9 / 10], sorted[sorted.size() * 99 / 100],
      sorted.back());
  std::vector<double> scenario_mean(s.scenarios, 0);
  for (int k = 0; k < s.scenarios; ++k) {
    double sum = 0;
    for (std::size_t g = 0; g < genomes.size(); ++g) sum += s.micros[g * s.scenarios + k];
    scenario_mean[k] = sum / genomes.size();
    std::printf("  scenario %d: mean %.0f us\n", k, scenario_mean[k]);
  }
  std::printf(
      "costs: round trip %.0f us per message, rank 0 %.1f us per message, serial %.2f ms "
      "per generation\n\n",
      costs.round_trip_us, costs.master_us, costs.serial_ms);

  const std::vector<Policy> policies = {
      {"design: guided packets, longest scenario first", 0, Order::kScenarioLongestFirst},
      {"guided packets, genome order", 0, Order::kNatural},
      {"fixed 1 skirmish a packet", 1, Order::kScenarioLongestFirst},
      {"fixed 8 skirmishes a packet", 8, Order::kScenarioLongestFirst},
      {"bound: guided, exact longest first (oracle)", 0, Order::kOracle}};
  for (const int pop : {50, 1000}) {
    std::printf("population %d (%d skirmishes a generation): efficiency (barrier share)\n", pop,
                pop * s.scenarios);
    std::printf("%-48s", "nodes x 32 cores");
    const std::vector<int> node_counts = {1, 2, 4, 8, 16, 32};
    for (int nodes : node_counts) std::printf(" %12d", nodes * 32);
    std::printf("\n");
    for (const Policy& policy : policies) {
      std::printf("%-48s", policy.name);
      for (int nodes : node_counts) {
        double work = 0, wall = 0, ideal = 0;
        std::mt19937_64 gen_rng(pop);  // the same generations for every policy and size
        for (int g = 0; g < generations; ++g) {
          std::vector<double> d;
          std::vector<int> scenario;
          for (int k = 0; k < pop; ++k) {
            const std::size_t genome = gen_rng() % genomes.size();
            for (int c = 0; c < s.scenarios; ++c)
              d.push_back(s.micros[genome * s.scenarios + c]), scenario.push_back(c);
          }
          const double sum = std::accumulate(d.begin(), d.end(), 0.0);
          work += sum;
          ideal += sum / (nodes * 32.0);
          wall += simulate(d, scenario, scenario_mean, nodes, 32, policy, costs);
        }
        std::printf(" %5.1f%% (%2.0f%%)", 100 * work / (nodes * 32.0 * wall),
                    100 * (wall - ideal) / wall);
      }
      std::printf("\n");
    }
    std::printf("\n");
  }
  return 0;
}
