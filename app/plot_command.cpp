#include "app/plot_command.hpp"

#include "base/text_formats.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "report/coevolution_figures.hpp"
#include "report/experiment_figures.hpp"
#include "report/front_files.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

constexpr int kMinSide = 100, kMaxSide = 20000;

// "800x600" -> (800, 600); false for anything else or sizes out of range.
bool parse_size(const std::string& text, int& width, int& height) {
  const std::optional<FrameSize> size = parse_frame_size(text);
  if (!size) return false;
  width = size->width, height = size->height;
  return width >= kMinSide && width <= kMaxSide && height >= kMinSide && height <= kMaxSide;
}

std::string run_name(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) p = fs::path(dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  const std::string name = p.filename().string();
  return name.empty() ? dir : name;
}

// Folder names label the runs; two runs in same-named folders (a/run, b/run)
// would be indistinguishable, so those keep the path as given.
std::vector<std::string> run_labels(const std::vector<std::string>& runs) {
  std::vector<std::string> names, labels;
  for (const auto& r : runs) names.push_back(run_name(r));
  for (std::size_t i = 0; i < runs.size(); ++i)
    labels.push_back(std::count(names.begin(), names.end(), names[i]) > 1 ? runs[i] : names[i]);
  return labels;
}

// The experiment's figure a kind draws, if it is one.
std::optional<report::ExperimentFigure> experiment_figure_of(PlotKind kind) {
  switch (kind) {
    case PlotKind::kUnions:
      return report::ExperimentFigure::kUnions;
    case PlotKind::kRandomChromosomes:
      return report::ExperimentFigure::kRandomChromosomes;
    case PlotKind::kRandomScenarios:
      return report::ExperimentFigure::kRandomScenarios;
    case PlotKind::kFrontEvolution:
    case PlotKind::kFronts:
    case PlotKind::kCiao:
    case PlotKind::kMasterTournament:
      break;
  }
  return std::nullopt;
}

void check_options(const PlotOptions& o) {
  const std::string kind(name_of(kPlotKindNames, o.kind));
  if (experiment_figure_of(o.kind)) {
    if (o.experiment.empty())
      throw InputError("--kind " + kind + " is drawn from --experiment DIR");
    if (!o.runs.empty()) throw InputError("--kind " + kind + " takes --experiment, not --run");
  } else {
    if (!o.experiment.empty())
      throw InputError("--kind " + kind +
                       " is drawn from --run directories; for an experiment's, pass "
                       "--run DIR/runs/NAME");
    if (o.runs.empty()) throw InputError("--run: at least one run directory is needed");
  }
  const bool one_run = o.kind == PlotKind::kFrontEvolution || o.kind == PlotKind::kCiao ||
                       o.kind == PlotKind::kMasterTournament;
  if (one_run && o.runs.size() != 1)
    throw InputError("--kind " + kind + " plots one run; " + std::to_string(o.runs.size()) +
                     " --run given");
  if (o.every < 1) throw InputError("--every: " + std::to_string(o.every) + ": must be >= 1");
  if (o.width < kMinSide || o.width > kMaxSide || o.height < kMinSide || o.height > kMaxSide)
    throw InputError("--size: " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     ": each side must be from " + std::to_string(kMinSide) + " to " +
                     std::to_string(kMaxSide));
}

report::Figure front_evolution(const PlotOptions& o) {
  const std::string& run = o.runs.front();
  return report::front_evolution_figure(
      run, o.every,
      o.title ? *o.title
              : run_name(run) + ": first front every " + std::to_string(o.every) +
                    (o.every == 1 ? " generation" : " generations"));
}

report::Figure final_fronts(const PlotOptions& o) {
  report::Figure f;
  const std::vector<std::string> labels = run_labels(o.runs);
  f.title = o.title              ? *o.title
            : o.runs.size() == 1 ? "Final front of " + labels.front()
                                 : "Final fronts of " + std::to_string(o.runs.size()) + " runs";
  std::vector<report::Point> all;
  for (std::size_t i = 0; i < o.runs.size(); ++i) {
    report::Series s;
    s.label = labels[i];
    s.points = report::front_of_generation(o.runs[i], report::last_generation(o.runs[i]));
    s.style = report::Series::kPoints;
    all.insert(all.end(), s.points.begin(), s.points.end());
    f.series.push_back(std::move(s));
  }
  report::Series combined;
  combined.label = "non-dominated";
  combined.points = report::nondominated(std::move(all));
  combined.style = report::Series::kLine;
  combined.colour = {0, 0, 0};
  f.series.push_back(std::move(combined));
  return f;
}

}  // namespace

report::Figure build_plot_figure(const PlotOptions& options) {
  check_options(options);
  if (const auto figure = experiment_figure_of(options.kind)) {
    report::Figure f = report::experiment_figure(*figure, options.experiment);
    if (options.title) f.title = *options.title;
    return f;
  }
  if (options.kind == PlotKind::kMasterTournament) {
    const std::string& run = options.runs.front();
    return report::master_tournament_figure(
        run, options.title ? *options.title : run_name(run) + ": master tournament");
  }
  if (options.kind == PlotKind::kCiao)
    throw std::logic_error("--kind ciao draws a matrix (build_ciao_figure)");
  return options.kind == PlotKind::kFronts ? final_fronts(options) : front_evolution(options);
}

report::MatrixFigure build_ciao_figure(const PlotOptions& options) {
  check_options(options);
  const std::string& run = options.runs.front();
  return report::ciao_figure(
      run, options.title ? *options.title
                         : run_name(run) + ": CIAO, every champion against every champion");
}

void run_plot(const PlotOptions& options) {
  check_options(options);
  const std::optional<report::FigureFormat> format = report::figure_format_of(options.out);
  if (!format) throw InputError(options.out + ": --out must end in .svg or .png");
  require_writable_location(options.out);
  if (options.kind == PlotKind::kCiao) {
    report::write_matrix_figure(build_ciao_figure(options), options.out, *format, options.width,
                                options.height);
    return;
  }
  const report::Figure figure = build_plot_figure(options);
  // A failed write is an I/O failure (IoError, exit 1), not bad input.
  report::write_figure(figure, options.out, *format, options.width, options.height);
}

void register_plot_command(CLI::App& parent) {
  auto opt = std::make_shared<PlotOptions>();
  auto size = std::make_shared<std::string>("800x600");
  auto title = std::make_shared<std::string>();
  auto kind = std::make_shared<std::string>();
  CLI::App* cmd = parent.add_subcommand(
      "plot",
      "Draw the paper's figures (SVG or PNG) from evolution run directories or an experiment "
      "directory");
  cmd->add_option("--run", opt->runs,
                  "Run directory (written by micro3d evolve); repeatable (front-evolution, "
                  "fronts); or a co-evolution run (ciao, master-tournament)");
  cmd->add_option("--experiment", opt->experiment,
                  "Experiment directory (written by micro3d experiment paper): unions, "
                  "random-chromosomes, random-scenarios");
  cmd->add_option("--kind", *kind,
                  "front-evolution: one run's first front every --every generations; "
                  "fronts: each run's final front and their non-dominated union; "
                  "unions: U0 and U_last with P0 and P_last; random-chromosomes: their means "
                  "with half-standard-deviation bars; random-scenarios: R0 and R_last; "
                  "ciao: a co-evolution run's champions against each other's (after micro3d "
                  "coevolve-measures); master-tournament: each champion's share of wins")
      ->required()
      ->check(CLI::IsMember(names_of(kPlotKindNames)));
  cmd->add_option("--out", opt->out, "Figure file: .svg or .png")->required();
  cmd->add_option("--every", opt->every, "front-evolution: generations between fronts")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--title", *title, "Title (default: made from the runs; \"\" for none)");
  cmd->add_option("--size", *size, "Image size WxH, in pixels")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& text) {
            int w = 0, h = 0;
            return parse_size(text, w, h)
                       ? std::string()
                       : "'" + text + "': expected WxH, each side " + std::to_string(kMinSide) +
                             " to " + std::to_string(kMaxSide);
          },
          "WxH", "size"));
  cmd->callback([opt, size, title, kind, cmd] {
    PlotOptions o = *opt;
    o.kind = *value_named(kPlotKindNames, *kind);  // checked against the names above
    if (cmd->count("--title") > 0) o.title = *title;
    parse_size(*size, o.width, o.height);
    run_plot(o);
  });
}

}  // namespace micro3d
