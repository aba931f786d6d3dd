#include "rundir/evolution_run.hpp"

#include <chrono>
#include <filesystem>

#include "base/atomic_file.hpp"
#include "base/rng.hpp"
#include "rundir/background_writer.hpp"
#include "rundir/interrupt.hpp"
#include "rundir/progress.hpp"
#include "rundir/run_files.hpp"
#include "rundir/run_lifecycle.hpp"

namespace micro3d {
std::uint64_t algorithm_seed(std::uint64_t run_seed) {
  return derive_seed(run_seed, 1);
}

RunResult run_evolution(Problem& problem, const RunSettings& settings) {
  namespace fs = std::filesystem;
  const fs::path dir(settings.dir);
  const std::string checkpoint_path = (dir / "checkpoint.json").string();
  const std::vector<std::string> names = problem.objective_names();
  const std::vector<double> reference = problem.reference_point();
  InterruptGuard guard;

  Checkpoint state;
  std::unique_ptr<Nsga2> ga;
  RunClock clock;
  // The files are written while the next generation is evaluated
  // (rundir/background_writer.hpp), from copies taken now.
  BackgroundWriter writer;
  auto record = [&] {
    const GenerationRecord r = summarise(*ga, reference, clock.elapsed());
    state.history.push_back(r);
    state.snapshot = ga->snapshot();
    writer.submit([dir, names, checkpoint_path, state, front = ga->first_front()] {
      // Data files first, the checkpoint last: a run killed in between
      // redoes this generation and rewrites the same bytes.
      const GenerationRecord& last = state.history.back();
      write_file_atomically((dir / generation_file_name(last.generation)).string(),
                            population_csv(state.snapshot.population, names));
      write_file_atomically((dir / "front.csv").string(), population_csv(front, names));
      write_file_atomically((dir / "generations.csv").string(),
                            generations_csv(state.history, names));
      write_file_atomically(checkpoint_path, checkpoint_json(state));
    });
    return r;
  };

  std::unique_ptr<GenerationProgress> progress;
  if (open_run_directory(settings.dir, settings.resume, {"population"}, settings.run_yaml) ==
      RunStart::kResumed) {
    state = read_checkpoint(checkpoint_path, problem.genome_bits(), problem.objective_count());
    clock.resume_at(state.history.back().seconds);
    ga = std::make_unique<Nsga2>(problem, settings.ga, state.snapshot);
    progress = std::make_unique<GenerationProgress>(settings.generations, names,
                                                    ga->generation() + 1, ga->evaluations());
  } else {
    progress = std::make_unique<GenerationProgress>(settings.generations, names);
    ga = std::make_unique<Nsga2>(problem, settings.ga, algorithm_seed(settings.seed));
  }
  RunResult result = RunResult::kFinished;
  try {
    if (ga->generation() < 0) {
      ga->initialize();
      const GenerationRecord r = record();
      if (settings.progress) progress->update(r, ga->cache().hits());
    }
    while (ga->generation() + 1 < settings.generations) {
      if (guard.stop_requested()) {
        result = RunResult::kInterrupted;
        break;
      }
      ga->advance();
      const GenerationRecord r = record();
      if (settings.progress) progress->update(r, ga->cache().hits());
    }
  } catch (const EvaluationInterrupted&) {
    // Evaluations given up part-way: the generation's files were never
    // written, and the last checkpoint is where --resume continues.
    result = RunResult::kInterrupted;
  }
  writer.wait();  // the last generation's files, whatever stopped the run
  if (guard.stop_requested()) result = RunResult::kInterrupted;
  if (settings.progress) progress->finish();
  return result;
}

}  // namespace micro3d
