#include "experiment/coevolution_progress.hpp"

#include "base/atomic_file.hpp"
#include "experiment/stage_counting.hpp"
#include "nsga2/coevolution_measures.hpp"
#include "report/coevolution_figures.hpp"
#include "rundir/measures_csv.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Every `every`-th generation's champion, and the last one (as
// coevolve-measures --every).
std::vector<Champion> every_nth(const std::vector<Champion>& all, int every) {
  std::vector<Champion> kept;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k].generation % every == 0 || k + 1 == all.size()) kept.push_back(all[k]);
  return kept;
}

void write_measures(const CoevolutionContext& c, const fs::path& run, StageWork& work) {
  c.say("progress measures of " + run.filename().string());
  CoevolutionResult r = read_coevolution_result(c, run);
  const std::vector<Champion> side0 = every_nth(r.stored.champions[0], c.scale.measures_every);
  const std::vector<Champion> side1 = every_nth(r.stored.champions[1], c.scale.measures_every);
  const std::vector<std::string> names = r.game->objective_names();
  CountedGame game(*r.game, Work::kMeasureSkirmishes, work);
  const std::vector<ChampionGame> games = champion_games(game, side0, side1, r.stored.generation);
  write_file_atomically((run / "ciao.csv").string(), ciao_csv(games, names));
  write_file_atomically((run / "master_tournament.csv").string(),
                        master_tournament_csv(master_tournament(games), names));
}

// DIR/figures/ciao-RUN and master-RUN, SVG and PNG, drawn by `micro3d
// plot`'s code (report/coevolution_figures).
void write_figures(const CoevolutionContext& c, const fs::path& run) {
  const std::string name = run.filename().string();
  const fs::path ciao = c.out / "figures" / ("ciao-" + name);
  const fs::path master = c.out / "figures" / ("master-" + name);
  const report::MatrixFigure m =
      report::ciao_figure(run.string(), name + ": CIAO, every champion against every champion");
  const report::Figure t =
      report::master_tournament_figure(run.string(), name + ": master tournament");
  for (const auto& [ext, format] : {std::pair{".svg", report::FigureFormat::kSvg},
                                    std::pair{".png", report::FigureFormat::kPng}}) {
    report::write_matrix_figure(m, ciao.string() + ext, format);
    report::write_figure(t, master.string() + ext, format);
  }
}

}  // namespace

std::vector<fs::path> measured_runs(const CoevolutionContext& c) {
  std::vector<fs::path> runs;
  for (int seed = 1; seed <= c.scale.seeds; ++seed) runs.push_back(c.coevolution_run(seed));
  runs.push_back(c.mixed_run());
  return runs;
}

std::vector<Stage> progress_stages(const CoevolutionContext& c) {
  std::vector<Stage> stages;
  for (const fs::path& run : measured_runs(c))
    stages.push_back({StageKind::kMeasures,
                      "measures " + run.filename().string(),
                      {c.settings.file, run / "checkpoint.json", run / "champions.csv"},
                      {run / "ciao.csv", run / "master_tournament.csv"},
                      [&c, run](StageWork& work) { write_measures(c, run, work); }});
  for (const fs::path& run : measured_runs(c)) {
    const std::string name = run.filename().string();
    Stage s{StageKind::kFigures,
            "figures " + name,
            {run / "ciao.csv", run / "master_tournament.csv"},
            {},
            [&c, run](StageWork&) { write_figures(c, run); }};
    for (const char* kind : {"ciao-", "master-"})
      for (const char* ext : {".svg", ".png"})
        s.outputs.push_back(c.out / "figures" / (kind + name + ext));
    stages.push_back(s);
  }
  return stages;
}

}  // namespace micro3d
