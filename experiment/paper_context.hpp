#pragma once
// What every stage of `micro3d experiment paper` may know: the options, the
// configuration, the scale and chain, the directory and the thread count.
#include <filesystem>
#include <string>

#include "experiment/paper_experiment.hpp"
#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"

namespace micro3d {

struct PaperContext {
  const PaperExperimentOptions& o;
  const SimConfig& sim;
  const PaperSettings& settings;
  const PaperScale& scale;
  const ExperimentSpec& vultures;  // the scale's experiment: every run's GA settings
  OpponentChain chain;
  std::filesystem::path out;
  int threads;

  // A progress line on stderr ("experiment: LINE") unless quiet.
  void say(const std::string& line) const;
};

}  // namespace micro3d
