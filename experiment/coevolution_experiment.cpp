// `micro3d experiment coevolution`: the stages in order. Each reads only
// the files the ones before it wrote, so running the command again redoes
// only what is missing or older than its inputs.
#include "experiment/coevolution_experiment.hpp"

#include <algorithm>
#include <chrono>

#include "base/input_error.hpp"
#include "experiment/coevolution_context.hpp"
#include "experiment/coevolution_progress.hpp"
#include "experiment/coevolution_report.hpp"
#include "experiment/coevolution_robustness.hpp"
#include "experiment/coevolution_runs.hpp"
#include "experiment/coevolution_videos.hpp"
#include "experiment/experiment_identity.hpp"
#include "experiment/gallery_stage.hpp"
#include "experiment/stage_log.hpp"
#include "nsga2/parallel.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

}  // namespace

void run_coevolution_experiment(const CoevolutionExperimentOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const SimConfig sim = load_sim_config(resolve_config_dir(o.config_dir));
  const CoevolutionExperimentSettings settings =
      load_coevolution_experiment_settings(sim.dir + "/experiments/coevolution-experiment.yaml");
  const CoevolutionScale& scale = find_coevolution_scale(settings, o.scale);
  const CoevolutionSpec coevolution = load_coevolution(scale.coevolution);
  const CoevolutionSpec mixed = load_coevolution(scale.mixed);
  const ExperimentSpec vultures = load_experiment(scale.vultures);
  const ExperimentSpec mixed_reference = load_experiment(scale.mixed_reference);
  const CoevolutionContext c{
      o,     sim,      settings,        scale, coevolution,
      mixed, vultures, mixed_reference, o.out, o.threads > 0 ? o.threads : default_thread_count()};
  // Checked before the long stages start.
  const auto& training = coevolution.scenarios;
  if (std::find(training.begin(), training.end(), scale.reel_scenario) == training.end())
    throw InputError(settings.file + ": scales." + scale.name + ".reel_scenario '" +
                     scale.reel_scenario + "' is not a training scenario of " + coevolution.file);
  settle_experiment_identity(c.out, {ExperimentKind::kCoevolution, scale.name, std::nullopt},
                             config_record(sim.dir, {settings.file, scale.coevolution, scale.mixed,
                                                     scale.vultures, scale.mixed_reference}),
                             o.redo_changed ? ConfigChange::kRedo : ConfigChange::kRefuse,
                             [&c](const std::string& line) { c.say(line); });
  for (const char* sub : {"runs", "experiments", "figures", "replays"})
    fs::create_directories(c.out / sub);
  c.say(scale.name + " scale into " + c.out.string());
  StageLog log(c.out, start);
  const int kept = log.run_all(coevolution_run_stages(c));
  if (kept > 0) c.say(std::to_string(kept) + " runs and files of stage 1 already done");
  log.run_all(progress_stages(c));
  log.run(robustness_stage(c));
  log.run_all(coevolution_replay_stages(c));
  const GalleryStageOptions gallery{c.out, o.render, o.video_size, o.no_videos,
                                    [&c](const std::string& line) { c.say(line); }};
  if (!o.no_videos) {
    // The arms-race clips first: the arms-race reel is joined from them.
    log.run_all(gallery_clip_stages(gallery));
    log.run_all(coevolution_video_stages(c));
  }
  log.run(coevolution_report_stage(c, start));
  log.run_all(gallery_stages(gallery));
  log.say_table([&c](const std::string& line) { c.say(line); });
}

}  // namespace micro3d
