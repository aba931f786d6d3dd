#include "experiment/paper_report_stage.hpp"

#include <algorithm>
#include <filesystem>

#include "base/atomic_file.hpp"
#include "experiment/paper_report.hpp"
#include "experiment/stage_fronts.hpp"
#include "replays/behaviour_summary.hpp"
#include "replays/replay_index.hpp"
#include "report/paper_claims.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// The .mp4 files of DIR/videos, by name.
std::vector<std::string> videos_of(const fs::path& out) {
  std::vector<std::string> videos;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(out / "videos", ec))
    if (f.path().extension() == ".mp4") videos.push_back(f.path().filename().string());
  std::sort(videos.begin(), videos.end());
  return videos;
}

// What the report says of the configuration and the runs.
void describe_runs(const PaperContext& c, const ChainPlan& plan, PaperReport& r) {
  const ExperimentSpec runs = load_experiment(plan.runs_experiment.string());
  const ChainDescription chain = describe_chain(c, plan);
  r.scale = c.scale.name;
  r.chain = chain_name(c.chain);
  r.stages = chain.stages;
  r.statistics_opponent = chain.statistics_opponent;
  r.plot_every = c.scale.plot_every;
  r.out = c.o.out;
  r.config_dir = c.sim.dir;
  r.experiment_file = plan.runs_experiment.string();
  r.seeds = c.scale.seeds;
  r.generations = runs.generations;
  r.population = runs.population;
  r.statistics_seed = c.settings.statistics_seed;
  r.random_scenarios = c.scale.random_scenarios;
  for (const GroupSpec& g : find_scenario(c.sim, "random").groups)
    (g.side == kPlayer ? r.random_scenario_vultures : r.random_scenario_zealots) += g.count;
}

// The numbers: P_last's extremes and the statistics.
void read_numbers(const PaperContext& c, PaperReport& r) {
  const std::vector<Individual> plast = read_front(c.out / "fronts" / "Plast.csv");
  for (int k = 0; k < 2; ++k) {
    r.top[k] = plast.front().objectives[k];
    r.bottom_right[k] = plast.back().objectives[k];
  }
  const std::string stats = (c.out / "stats" / "evaluations.json").string();
  r.random_training = report::read_objective_stats(stats, "random_training");
  r.random_random = report::read_objective_stats(stats, "random_random");
  r.r0 = report::read_objective_stats(stats, "R0");
  r.rlast = report::read_objective_stats(stats, "Rlast");
}

// The replays the experiment recorded (each folder's index.json), each
// folder's sides summarised (docs/BEHAVIOUR.md, "Summaries").
std::vector<PaperBehaviour> read_behaviour(const PaperContext& c) {
  std::vector<PaperBehaviour> out;
  for (const char* group : {"vultures", "zealots"}) {
    const fs::path folder = c.out / "replays" / group;
    if (!fs::exists(folder / "index.json")) continue;
    std::vector<std::string> files;
    for (const replay::IndexedReplay& x :
         replay::read_replay_index((folder / "index.json").string()).replays)
      files.push_back((folder / x.file).string());
    if (files.empty()) continue;
    out.push_back({std::string("replays/") + group, replay::summarise_replay_files(files)});
  }
  return out;
}

void write_report(const PaperContext& c, const ChainPlan& plan,
                  std::chrono::steady_clock::time_point start, double earlier_seconds) {
  PaperReport r;
  describe_runs(c, plan, r);
  read_numbers(c, r);
  r.videos = videos_of(c.out);
  r.behaviour = read_behaviour(c);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.total_seconds = earlier_seconds + r.seconds;
  r.claims = report::score_paper_claims(c.out.string(), r.random_scenario_zealots,
                                        r.random_scenario_vultures);
  write_file_atomically((c.out / "claims.json").string(),
                        report::paper_claims_json(r.claims).dump(1) + "\n");
  write_file_atomically((c.out / "report.md").string(), paper_report_markdown(r));
  c.say("report: " + (c.out / "report.md").string());
}

}  // namespace

Stage report_stage(const PaperContext& c, const ChainPlan& plan,
                   std::chrono::steady_clock::time_point start, double earlier_seconds) {
  Stage s{StageKind::kReport,
          "report",
          {c.out / "fronts" / "Plast.csv", c.out / "stats" / "evaluations.json"},
          {c.out / "report.md", c.out / "claims.json"},
          [&c, &plan, start, earlier_seconds](StageWork&) {
            write_report(c, plan, start, earlier_seconds);
          }};
  for (const auto& v : videos_of(c.out)) s.inputs.push_back(c.out / "videos" / v);
  return s;
}

}  // namespace micro3d
