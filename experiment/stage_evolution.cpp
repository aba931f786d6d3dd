#include "experiment/stage_evolution.hpp"

#include <cstdio>

#include "base/input_error.hpp"
#include "experiment/stage_counting.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "micro/run_yaml.hpp"
#include "rundir/evolution_run.hpp"
#include "rundir/interrupt.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

void evolve_run(const SimConfig& sim, int threads, bool quiet, const std::string& experiment_file,
                std::uint64_t seed, const fs::path& dir, StageWork& work) {
  if (!quiet) std::fprintf(stderr, "experiment: run %s\n", dir.filename().string().c_str());
  const ExperimentSpec e = load_experiment(experiment_file);
  const MicroProblemSpec spec = make_problem_spec(sim, e, seed, threads);
  const std::unique_ptr<MicroProblem> problem = make_micro_problem(sim, spec);
  RunSettings s;
  s.dir = dir.string();
  s.generations = e.generations;
  s.resume = fs::exists(dir / "checkpoint.json");
  const std::string config = effective_config_yaml(sim, e, spec);
  if (s.resume) {
    // The experiment directory's files were checked (experiment_identity);
    // this checks the run itself, made by an older micro3d or by hand.
    const StoredRun stored = read_stored_run((dir / "run.yaml").string());
    if (stored.seed != seed)
      throw InputError(dir.string() + ": the run has seed " + std::to_string(stored.seed) +
                       ", not " + std::to_string(seed) +
                       "; remove the run to redo it, or choose another --out");
    require_same_run_config(dir.string(), stored, config, kEvolutionBlocks,
                            "remove the run to redo it, or choose another --out");
  }
  s.run_yaml = run_yaml_text(config, seed, e.generations, experiment_file, sim.dir);
  s.ga = {e.population, e.crossover_probability, e.mutation_probability};
  s.seed = seed;
  s.progress = !quiet;
  CountedProblem counted(*problem, Work::kEvolutionSkirmishes, work);
  if (run_evolution(counted, s) == RunResult::kInterrupted)
    throw RunInterrupted(dir.string() + ": interrupted; run the same command again to continue");
}

}  // namespace

std::string run_name(const std::string& side, int seed) {
  char number[16];
  std::snprintf(number, sizeof number, "%02d", seed);
  return side + "-seed-" + number;
}

Stage evolution_stage(const SimConfig& sim, int threads, bool quiet,
                      const fs::path& experiment_file, int generations, std::uint64_t seed,
                      const fs::path& dir) {
  // Evolution writes each generation's population, then the front, then
  // the checkpoint. With the last population as an input, a front and
  // checkpoint older than it (a run killed between the two files) leave the
  // run not done, and it continues from its checkpoint.
  return {StageKind::kEvolution,
          "run " + dir.filename().string(),
          {experiment_file, dir / generation_file_name(generations - 1)},
          {dir / "front.csv", dir / "checkpoint.json"},
          [&sim, threads, quiet, experiment_file, seed, dir](StageWork& work) {
            evolve_run(sim, threads, quiet, experiment_file.string(), seed, dir, work);
          }};
}

Stage evolution_stage(const PaperContext& c, const fs::path& experiment_file, std::uint64_t seed,
                      const fs::path& dir) {
  return evolution_stage(c.sim, c.threads, c.o.quiet, experiment_file, c.vultures.generations, seed,
                         dir);
}

}  // namespace micro3d
