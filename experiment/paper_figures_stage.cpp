#include "experiment/paper_figures_stage.hpp"

#include <string>
#include <vector>

#include "report/experiment_figures.hpp"
#include "report/figure.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

const char* const kVultures = "vultures-front-evolution";
const char* const kZealots = "zealots-front-evolution";

std::vector<std::string> figure_names() {
  std::vector<std::string> names{kVultures, kZealots};
  for (const auto& [figure, name] : report::kExperimentFigureNames) names.emplace_back(name);
  return names;
}

void write_both(const report::Figure& f, const fs::path& base) {
  report::write_figure(f, base.string() + ".svg", report::FigureFormat::kSvg);
  report::write_figure(f, base.string() + ".png", report::FigureFormat::kPng);
}

void write_figures(const PaperContext& c, const fs::path& first_run, const fs::path& zealot_run) {
  const fs::path fig = c.out / "figures";
  write_both(report::front_evolution_figure(first_run.string(), c.scale.plot_every,
                                            "FVultures evolving against FZealots (seed 1)"),
             fig / kVultures);
  write_both(report::front_evolution_figure(zealot_run.string(), c.scale.plot_every,
                                            "FZealots evolving against an evolved FVulture"),
             fig / kZealots);
  for (const auto& [figure, name] : report::kExperimentFigureNames)
    write_both(report::experiment_figure(figure, c.out.string()), fig / name);
}

}  // namespace

Stage figures_stage(const PaperContext& c, const fs::path& first_run, const fs::path& zealot_run) {
  const std::string last = generation_file_name(c.vultures.generations - 1);
  Stage s{StageKind::kFigures,
          "figures",
          {first_run / last, zealot_run / last, c.out / "stats" / "evaluations.json"},
          {},
          [&c, first_run, zealot_run](StageWork&) { write_figures(c, first_run, zealot_run); }};
  for (const char* f : {"U0.csv", "Ulast.csv", "P0.csv", "Plast.csv"})
    s.inputs.push_back(c.out / "fronts" / f);
  for (const std::string& name : figure_names())
    for (const char* ext : {".svg", ".png"}) s.outputs.push_back(c.out / "figures" / (name + ext));
  return s;
}

}  // namespace micro3d
