#pragma once
// What every stage of `micro3d experiment coevolution` may know: the
// options, the configuration, the scale with its experiment files read, the
// directory and its runs, the thread count.
#include <filesystem>
#include <memory>
#include <string>

#include "experiment/coevolution_experiment.hpp"
#include "experiment/coevolution_settings.hpp"
#include "loaders/coevolution_spec.hpp"
#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"
#include "micro/micro_game.hpp"
#include "rundir/coevolution_run.hpp"

namespace micro3d {

struct CoevolutionContext {
  const CoevolutionExperimentOptions& o;
  const SimConfig& sim;
  const CoevolutionExperimentSettings& settings;
  const CoevolutionScale& scale;
  const CoevolutionSpec& coevolution;  // FVultures against FZealots
  const CoevolutionSpec& mixed;        // mixed sides
  const ExperimentSpec& vultures;      // one-sided FVultures against the baseline
  const ExperimentSpec& mixed_reference;
  std::filesystem::path out;
  int threads;

  // A progress line on stderr ("experiment: LINE") unless quiet.
  void say(const std::string& line) const;

  // DIR/runs/coevolution-seed-NN, the co-evolution runs.
  std::filesystem::path coevolution_run(int seed) const;
  std::filesystem::path mixed_run() const;            // runs/mixed-seed-01
  std::filesystem::path vulture_run() const;          // runs/vultures-seed-01
  std::filesystem::path zealot_run() const;           // runs/zealots-seed-01
  std::filesystem::path mixed_reference_run() const;  // runs/mixed-reference-seed-01
  std::filesystem::path zealots_experiment() const;   // experiments/zealots.yaml
};

// A finished co-evolution run of the experiment read back: its game
// (rebuilt from run.yaml's experiment file, checked unchanged) and its
// champions.
struct CoevolutionResult {
  std::filesystem::path dir;
  CoevolutionSpec spec;
  std::uint64_t seed = 0;
  std::unique_ptr<MicroGame> game;
  StoredCoevolution stored;
  // Side `side`'s champion of the last generation.
  const Champion& final_champion(int side) const { return stored.champions[side].back(); }
};
CoevolutionResult read_coevolution_result(const CoevolutionContext& c,
                                          const std::filesystem::path& dir);

// The wall time of a run (the last row of a generations.csv), or -1.
double run_seconds(const std::filesystem::path& generations_csv);

}  // namespace micro3d
