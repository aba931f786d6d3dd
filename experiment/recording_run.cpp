#include "experiment/recording_run.hpp"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "base/input_error.hpp"
#include "micro/experiment_setup.hpp"
#include "micro/run_yaml.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {

namespace {

ControllerSource unlabelled_fixed_source(const SimConfig& sim, const ExperimentSpec& e) {
  namespace fs = std::filesystem;
  switch (e.fixed.kind) {
    case FixedController::Kind::kParams:
      return params_source(e.fixed.path);
    case FixedController::Kind::kChromosome:
      return chromosome_source(e.fixed.bits, "fixed chromosome");
    case FixedController::Kind::kFront:
      return chromosome_source(bits_to_string(front_member_genome(e.fixed.path, e.fixed.member)),
                               "member " + e.fixed.member + " of " +
                                   fs::path(e.fixed.path).parent_path().filename().string());
    case FixedController::Kind::kBaseline:
      break;
  }
  return baseline_source(sim);
}

}  // namespace

ControllerSource fixed_source(const SimConfig& sim, const ExperimentSpec& e) {
  ControllerSource s = unlabelled_fixed_source(sim, e);
  if (!e.fixed.label.empty()) s.label = e.fixed.label;
  return s;
}

RecordableRun load_recordable_run(const std::string& run_dir, const std::string& config_dir) {
  const std::filesystem::path run(run_dir);
  const StoredRun stored = read_stored_run((run / "run.yaml").string());
  RecordableRun r;
  r.sim = load_sim_config(config_dir.empty() ? stored.config_dir : config_dir);
  r.experiment = load_experiment(stored.experiment_file);
  r.spec = make_problem_spec(r.sim, r.experiment, stored.seed, 1);
  require_same_run_config(run_dir, stored, effective_config_yaml(r.sim, r.experiment, r.spec),
                          kEvolutionBlocks, "its members cannot be replayed faithfully");
  const MicroProblem problem(r.spec);
  const Checkpoint checkpoint = read_checkpoint((run / "checkpoint.json").string(),
                                                problem.genome_bits(), problem.objective_count());
  r.seed = stored.seed;
  r.generation = checkpoint.snapshot.generation;
  r.front = read_population_csv((run / "front.csv").string(), problem.objective_names());
  return r;
}

}  // namespace micro3d
