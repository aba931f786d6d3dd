#pragma once
// Turns an experiment file and the simulator configuration into a micro
// problem and the text of run.yaml's `config` block.
#include <string>

#include "evolve/micro_problem.hpp"
#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {

// The controller of a front member: an id, "most-damage-done" or
// "most-survival" (ties: the other objective, then the lowest id).
Chromosome front_member_chromosome(const std::string& front_path, const std::string& member);
ControllerParams front_member_controller(const std::string& front_path, const std::string& member);

MicroProblemSpec make_problem_spec(const SimConfig& sim, const ExperimentSpec& experiment,
                                   std::uint64_t seed, int threads);

// Everything that decides a run's results except the seed and the number of
// generations, as YAML: the experiment, the resolved fixed controller, the
// simulator configuration. Two runs may be joined by --resume only when
// these texts are equal.
std::string effective_config_yaml(const SimConfig& sim, const ExperimentSpec& experiment,
                                  const MicroProblemSpec& problem);

}  // namespace micro3d
