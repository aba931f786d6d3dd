#pragma once
// `micro3d plot`: the paper's figures from evolution run directories and
// from experiment directories (`micro3d experiment paper`).
#include <optional>
#include <string>
#include <vector>

#include "base/enum_names.hpp"
#include "report/figure.hpp"
#include "report/matrix_figure.hpp"

namespace CLI {
class App;
}

namespace micro3d {

// The figures `plot --kind` draws: two from run directories, the rest
// report::ExperimentFigure's, from an experiment directory.
// ciao and master-tournament: from a co-evolution run directory's measures.
enum class PlotKind {
  kFrontEvolution,
  kFronts,
  kUnions,
  kRandomChromosomes,
  kRandomScenarios,
  kCiao,
  kMasterTournament
};
inline constexpr EnumNames<PlotKind, 7> kPlotKindNames{
    {{PlotKind::kFrontEvolution, "front-evolution"},
     {PlotKind::kFronts, "fronts"},
     {PlotKind::kUnions, "unions"},
     {PlotKind::kRandomChromosomes, "random-chromosomes"},
     {PlotKind::kRandomScenarios, "random-scenarios"},
     {PlotKind::kCiao, "ciao"},
     {PlotKind::kMasterTournament, "master-tournament"}}};

struct PlotOptions {
  std::vector<std::string> runs;  // front-evolution (one), fronts (any number)
  std::string experiment;         // unions, random-chromosomes, random-scenarios
  PlotKind kind = PlotKind::kFronts;
  std::string out;  // .svg or .png
  int every = 5;
  std::optional<std::string> title;  // unset: a title made from the runs
  int width = 800, height = 600;
};

// The figure `options` describe, read from the runs (writes nothing); not
// for ciao, a matrix (build_ciao_figure).
// Throws InputError naming the file or option at fault.
report::Figure build_plot_figure(const PlotOptions& options);
report::MatrixFigure build_ciao_figure(const PlotOptions& options);

// Checks the output location first, so a bad --out costs no reading; throws
// InputError naming the file or option at fault.
void run_plot(const PlotOptions& options);

void register_plot_command(CLI::App& parent);

}  // namespace micro3d
