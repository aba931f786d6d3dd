#include "cluster/cluster_backend.hpp"

#include <algorithm>
#include <numeric>

#include "cluster/micro_recipe.hpp"

namespace micro3d::cluster {
namespace {

// Running mean wall time of each scenario's skirmishes on the workers.
class ScenarioTimes {
 public:
  explicit ScenarioTimes(int scenarios) : sum_(scenarios, 0), count_(scenarios, 0) {}

  // Task indices, the slowest scenarios' first (stable, so ties keep order).
  template <class ScenarioOf>
  std::vector<int> order(int tasks, ScenarioOf scenario_of) const {
    std::vector<double> mean(sum_.size(), 0);
    for (std::size_t s = 0; s < sum_.size(); ++s)
      if (count_[s]) mean[s] = sum_[s] / static_cast<double>(count_[s]);
    std::vector<int> order(tasks);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return mean[scenario_of(a)] > mean[scenario_of(b)]; });
    return order;
  }
  template <class ScenarioOf>
  void add(const BatchStats& stats, ScenarioOf scenario_of) {
    for (std::size_t t = 0; t < stats.task_micros.size(); ++t) {
      const int s = scenario_of(static_cast<int>(t));
      sum_[s] += stats.task_micros[t];
      ++count_[s];
    }
  }

 private:
  std::vector<double> sum_;
  std::vector<std::uint64_t> count_;
};

}  // namespace

class RemoteProblem : public MicroProblem {
 public:
  RemoteProblem(ClusterBackend& backend, const SimConfig& sim, MicroProblemSpec spec)
      : MicroProblem(std::move(spec)),
        backend_(backend),
        id_(backend.dispatcher_.define(RecipeKind::kProblem, problem_recipe(sim, this->spec()))),
        times_(static_cast<int>(this->spec().scenarios.size())) {}
  ~RemoteProblem() override { backend_.dispatcher_.forget(id_); }

  void evaluate(std::span<const Genome> genomes, int generation, std::span<double> out) override {
    const int scenarios = static_cast<int>(spec().scenarios.size());
    const int tasks = static_cast<int>(genomes.size()) * scenarios;
    if (tasks == 0) return;
    auto scenario_of = [scenarios](int t) { return t % scenarios; };
    const std::vector<int> order = times_.order(tasks, scenario_of);
    std::vector<double> results(2 * static_cast<std::size_t>(tasks));
    BatchStats& stats = backend_.last_;
    stats = {};
    backend_.dispatcher_.run(
        id_, generation, tasks,
        [&](int t, ByteWriter& w) {
          w.u32(static_cast<std::uint32_t>(t % scenarios));
          w.genome(genomes[t / scenarios]);
        },
        2, results, order, &stats);
    times_.add(stats, scenario_of);
    std::vector<SideObjectives> skirmishes(tasks);
    for (int t = 0; t < tasks; ++t) skirmishes[t] = {results[2 * t], results[2 * t + 1]};
    mean_objectives(skirmishes, scenarios, out);
  }

 private:
  ClusterBackend& backend_;
  std::uint32_t id_;
  ScenarioTimes times_;
};

class RemoteGame : public MicroGame {
 public:
  RemoteGame(ClusterBackend& backend, const SimConfig& sim, MicroGameSpec spec)
      : MicroGame(std::move(spec)),
        backend_(backend),
        id_(backend.dispatcher_.define(RecipeKind::kGame, game_recipe(sim, this->spec()))),
        times_(scenario_count()) {}
  ~RemoteGame() override { backend_.dispatcher_.forget(id_); }

  void play(std::span<const GamePairing> pairings, int generation,
            std::span<GameResult> out) override {
    const int tasks = static_cast<int>(pairings.size());
    if (tasks == 0) return;
    auto scenario_of = [&](int t) { return pairings[t].scenario; };
    const std::vector<int> order = times_.order(tasks, scenario_of);
    std::vector<double> results(4 * static_cast<std::size_t>(tasks));
    BatchStats& stats = backend_.last_;
    stats = {};
    backend_.dispatcher_.run(
        id_, generation, tasks,
        [&](int t, ByteWriter& w) {
          w.u32(static_cast<std::uint32_t>(pairings[t].scenario));
          for (int side = 0; side < kGameSides; ++side) w.genome(*pairings[t].genomes[side]);
        },
        4, results, order, &stats);
    times_.add(stats, scenario_of);
    for (int t = 0; t < tasks; ++t)
      for (int side = 0; side < kGameSides; ++side)
        out[t].objectives[side] = {results[4 * t + 2 * side], results[4 * t + 2 * side + 1]};
  }

 private:
  ClusterBackend& backend_;
  std::uint32_t id_;
  ScenarioTimes times_;
};

std::unique_ptr<MicroProblem> ClusterBackend::micro_problem(const SimConfig& sim,
                                                            MicroProblemSpec spec) {
  return std::make_unique<RemoteProblem>(*this, sim, std::move(spec));
}

std::unique_ptr<MicroGame> ClusterBackend::micro_game(const SimConfig& sim, MicroGameSpec spec) {
  return std::make_unique<RemoteGame>(*this, sim, std::move(spec));
}

}  // namespace micro3d::cluster
