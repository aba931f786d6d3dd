#include "report/coevolution_figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "base/input_error.hpp"
#include "rundir/measures_csv.hpp"

namespace micro3d::report {
namespace {

const std::vector<std::string> kObjectives = {"damage_done", "survival"};

std::string measures_file(const std::string& run_dir, const std::string& name) {
  const std::string path = (std::filesystem::path(run_dir) / name).string();
  if (!std::filesystem::exists(path))
    throw InputError(path + ": no such file (write it with micro3d coevolve-measures --run " +
                     run_dir + ")");
  return path;
}

}  // namespace

MatrixFigure ciao_figure(const std::string& run_dir, const std::string& title) {
  const std::vector<ChampionGame> games =
      read_ciao_csv(measures_file(run_dir, "ciao.csv"), kObjectives);
  MatrixFigure f;
  f.title = title;
  f.y_label = "player champion's generation";
  f.x_label = "opponent champion's generation";
  for (const auto& g : games) {
    f.rows.push_back(g.generations[0]);
    f.columns.push_back(g.generations[1]);
  }
  for (auto* axis : {&f.rows, &f.columns}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  f.values.assign(f.rows.size() * f.columns.size(), std::numeric_limits<double>::quiet_NaN());
  double largest = 0;
  for (const auto& g : games) {
    const auto r =
        std::lower_bound(f.rows.begin(), f.rows.end(), g.generations[0]) - f.rows.begin();
    const auto c =
        std::lower_bound(f.columns.begin(), f.columns.end(), g.generations[1]) - f.columns.begin();
    f.values[r * f.columns.size() + c] = g.margin;
    largest = std::max(largest, std::fabs(g.margin));
  }
  // Symmetric about a draw; the margin of two objectives in [0, 1] is at
  // most 2 in size.
  f.limit = largest > 0 ? largest : 1;
  f.high_label = "player wins";
  f.low_label = "opponent wins";
  f.bar_label = "margin: player's (damage done + survival) - opponent's";
  return f;
}

Figure master_tournament_figure(const std::string& run_dir, const std::string& title) {
  const std::vector<MasterScore> scores =
      read_master_tournament_csv(measures_file(run_dir, "master_tournament.csv"), kObjectives);
  Figure f;
  f.title = title;
  f.x_label = "generation of the champion";
  f.y_label = "score against every champion of the other side";
  Series sides[2];
  sides[0].label = "player";
  sides[1].label = "opponent";
  sides[0].colour = Rgb{0.0, 0.447, 0.698};
  sides[1].colour = Rgb{0.835, 0.369, 0.0};
  int last = 1;
  for (const auto& s : scores) {
    sides[s.side].points.emplace_back(s.generation, s.score);
    last = std::max(last, s.generation);
  }
  for (auto& s : sides) {
    s.style = Series::kPointsAndLine;
    f.series.push_back(std::move(s));
  }
  f.x_min = 0;
  f.x_max = last;
  f.y_min = 0;
  f.y_max = 1;
  return f;
}

}  // namespace micro3d::report
