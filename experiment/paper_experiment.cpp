// `micro3d experiment paper`: the stages in order. The opponent chain
// decides only which runs play whom (experiment/paper_opponent_chain.hpp);
// everything after the runs (statistics, figures, replays, videos, report)
// is the same for both chains, reading the files the runs left.
#include "experiment/paper_experiment.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "base/input_error.hpp"
#include "experiment/experiment_identity.hpp"
#include "experiment/gallery_stage.hpp"
#include "experiment/paper_context.hpp"
#include "experiment/paper_figures_stage.hpp"
#include "experiment/paper_opponent_chain.hpp"
#include "experiment/paper_replays.hpp"
#include "experiment/paper_report_stage.hpp"
#include "experiment/paper_statistics_stage.hpp"
#include "experiment/paper_videos.hpp"
#include "experiment/stage_log.hpp"
#include "nsga2/parallel.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

}  // namespace

void PaperContext::say(const std::string& line) const {
  if (!o.quiet) std::fprintf(stderr, "experiment: %s\n", line.c_str());
}

void run_paper_experiment(const PaperExperimentOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const SimConfig sim = load_sim_config(resolve_config_dir(o.config_dir));
  const PaperSettings settings = load_paper_settings(sim.dir + "/experiments/paper.yaml");
  const PaperScale& scale = find_paper_scale(settings, o.scale);
  const OpponentChain chain = o.chain.empty() ? scale.chain : parse_chain(o.chain, "--chain");
  const ExperimentSpec vultures = load_experiment(scale.experiment_file);
  const PaperContext c{
      o,        sim,   settings, scale,
      vultures, chain, o.out,    o.threads > 0 ? o.threads : default_thread_count()};
  settle_experiment_identity(c.out, {ExperimentKind::kPaper, scale.name, chain},
                             config_record(sim.dir, {settings.file, scale.experiment_file}),
                             o.redo_changed ? ConfigChange::kRedo : ConfigChange::kRefuse,
                             [&c](const std::string& line) { c.say(line); });
  for (const char* sub : {"runs", "fronts", "stats", "figures", "experiments"})
    fs::create_directories(c.out / sub);
  c.say(std::string("chain ") + chain_name(chain));

  StageLog log(c.out, start, o.on_stage);
  const ChainPlan plan = plan_chain(c);
  log.run_all(plan.stages);
  log.run_all({statistics_stage(c, plan.runs_experiment),
               figures_stage(c, plan.first, plan.zealots), replays_stage(c, plan.zealots)});
  if (!o.no_videos) {
    const int kept = log.run_all(video_stages(c));
    if (kept > 0)
      c.say("videos: " + std::to_string(kept) + " already rendered in " +
            (c.out / "videos").string());
  }
  log.run(report_stage(c, plan, start, log.earlier_seconds()));
  log.run_all(gallery_stages({c.out, o.render, o.video_size, o.no_videos,
                              [&c](const std::string& line) { c.say(line); }}));
  log.say_table([&c](const std::string& line) { c.say(line); });
}

}  // namespace micro3d
