#pragma once
// An evolution run directory read back to replay its members: its
// configuration (checked to be the one the run was made with), problem,
// fixed controller and final front. Used by `micro3d record`, `micro3d
// evaluate --front RUN` and the experiment's replays.
#include <cstdint>
#include <string>
#include <vector>

#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"
#include "micro/micro_problem.hpp"
#include "nsga2/nsga2.hpp"
#include "recorder/skirmish_inputs.hpp"

namespace micro3d {

struct RecordableRun {
  SimConfig sim;
  ExperimentSpec experiment;
  MicroProblemSpec spec;
  std::uint64_t seed = 0;
  int generation = 0;  // the checkpoint's, i.e. the front's
  std::vector<Individual> front;
};

// `config_dir` empty: the run's own. Throws InputError naming the run.
RecordableRun load_recordable_run(const std::string& run, const std::string& config_dir);

// The controller of the side that does not evolve, as the experiment says.
ControllerSource fixed_source(const SimConfig& sim, const ExperimentSpec& e);

}  // namespace micro3d
