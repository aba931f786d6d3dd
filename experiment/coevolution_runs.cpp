#include "experiment/coevolution_runs.hpp"

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "experiment/stage_counting.hpp"
#include "experiment/stage_evolution.hpp"
#include "experiment/stage_experiment.hpp"
#include "experiment/stage_fronts.hpp"
#include "micro/coevolution_setup.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "micro/run_yaml.hpp"
#include "rundir/evolution_run.hpp"
#include "rundir/interrupt.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// As `micro3d coevolve --config FILE --out DIR --seed SEED`, continuing from
// the checkpoint when there is one.
void coevolve_run(const CoevolutionContext& c, const CoevolutionSpec& spec, std::uint64_t seed,
                  const fs::path& dir, StageWork& work) {
  c.say("co-evolution " + dir.filename().string());
  const MicroGameSpec game_spec = make_game_spec(c.sim, spec, seed, c.threads);
  const std::unique_ptr<MicroGame> game = make_micro_game(c.sim, game_spec);
  CoevolutionRunSettings s;
  s.dir = dir.string();
  s.generations = spec.generations;
  s.resume = fs::exists(dir / "checkpoint.json");
  s.run_yaml = run_yaml_text(coevolution_config_yaml(c.sim, spec, game_spec), seed,
                             spec.generations, spec.file, c.sim.dir);
  s.coevolution = coevolution_settings(spec);
  s.seed = seed;
  s.progress = !c.o.quiet;
  fs::create_directories(dir);
  CountedGame counted(*game, Work::kCoevolutionSkirmishes, work);
  if (run_coevolution(counted, s) == RunResult::kInterrupted)
    throw RunInterrupted(dir.string() + ": interrupted; run the same command again to continue");
}

// A run writes each generation's populations, then its other files, the
// checkpoint last: with the last population an input, a run killed between
// the two is not done and continues from its checkpoint.
Stage coevolution_stage(const CoevolutionContext& c, const CoevolutionSpec& spec, int seed,
                        const fs::path& dir) {
  const int last = spec.generations - 1;
  return {StageKind::kCoevolution,
          "co-evolution " + dir.filename().string(),
          {spec.file, dir / "player" / generation_file_name(last),
           dir / "opponent" / generation_file_name(last)},
          {dir / "champions.csv", dir / "checkpoint.json"},
          [&c, &spec, seed, dir](StageWork& work) { coevolve_run(c, spec, seed, dir, work); }};
}

Stage evolution_run_stage(const CoevolutionContext& c, const fs::path& experiment_file,
                          int generations, const fs::path& dir) {
  return evolution_stage(c.sim, c.threads, c.o.quiet, experiment_file, generations, 1, dir);
}

// experiments/zealots.yaml: FZealots against the vulture run's front member
// with the most damage done, with the vultures' scenarios, placements, tick
// limit and GA settings (the paper's chain, its second step).
Stage zealots_experiment_stage(const CoevolutionContext& c) {
  const fs::path front = c.vulture_run() / "front.csv";
  return {StageKind::kFiles,
          "experiments/zealots.yaml",
          {front},
          {c.zealots_experiment()},
          [&c, front](StageWork&) {
            const std::string name = "runs/vultures-seed-01/front.csv";
            const Individual m = front_member(read_front(front), name, "most-damage-done");
            write_file_atomically(
                c.zealots_experiment().string(),
                stage_experiment_yaml(c.vultures, "coevolution-reference-zealots",
                                      "FZealots evolving against the FVulture with the most "
                                      "damage done, " +
                                          member_text(m, name),
                                      1, m, member_label(m, front)));
          }};
}

}  // namespace

std::vector<Stage> coevolution_run_stages(const CoevolutionContext& c) {
  std::vector<Stage> stages;
  for (int seed = 1; seed <= c.scale.seeds; ++seed)
    stages.push_back(coevolution_stage(c, c.coevolution, seed, c.coevolution_run(seed)));
  stages.push_back(coevolution_stage(c, c.mixed, 1, c.mixed_run()));
  stages.push_back(
      evolution_run_stage(c, c.scale.vultures, c.vultures.generations, c.vulture_run()));
  stages.push_back(zealots_experiment_stage(c));
  stages.push_back(
      evolution_run_stage(c, c.zealots_experiment(), c.vultures.generations, c.zealot_run()));
  stages.push_back(evolution_run_stage(c, c.scale.mixed_reference, c.mixed_reference.generations,
                                       c.mixed_reference_run()));
  return stages;
}

}  // namespace micro3d
