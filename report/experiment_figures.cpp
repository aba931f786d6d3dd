#include "report/experiment_figures.hpp"

#include <filesystem>

#include "base/input_error.hpp"
#include "report/front_files.hpp"

namespace micro3d::report {
namespace {

namespace fs = std::filesystem;

// The run whose generations name U_last and P_last (all runs have as many).
int last_generation_of(const fs::path& experiment) {
  return last_generation((experiment / "runs" / "vultures-seed-01").string());
}

Series means_with_bars(const std::string& label, const ObjectiveStats& s) {
  return {label, {{s.mean[0], s.mean[1]}}, Series::kErrorBars, {}, {{s.std[0] / 2, s.std[1] / 2}}};
}

Figure unions(const fs::path& dir) {
  const std::string last = std::to_string(last_generation_of(dir));
  auto set = [&](const char* name) {
    return read_objectives((dir / "fronts" / (std::string(name) + ".csv")).string());
  };
  Figure f;
  f.title = "Union of fronts: generation 0 and the last, with their non-dominated sets";
  f.series.push_back({"U0", set("U0"), Series::kPoints, {}, {}});
  f.series.push_back({"U" + last, set("Ulast"), Series::kPoints, {}, {}});
  f.series.push_back({"P0", set("P0"), Series::kLine, {}, {}});
  f.series.push_back({"P" + last, set("Plast"), Series::kLine, {}, {}});
  return f;
}

Figure random_chromosomes(const fs::path& dir) {
  const std::string stats = (dir / "stats" / "evaluations.json").string();
  Figure f;
  f.title = "Random chromosomes: means with half-standard-deviation bars";
  f.series.push_back(
      means_with_bars("training scenarios", read_objective_stats(stats, "random_training")));
  f.series.push_back(
      means_with_bars("random scenarios", read_objective_stats(stats, "random_random")));
  return f;
}

Figure random_scenarios(const fs::path& dir) {
  const std::string last = std::to_string(last_generation_of(dir));
  const std::string stats = (dir / "stats" / "evaluations.json").string();
  Figure f;
  f.title = "P0 and P" + last + " on random scenarios (R0, R" + last + ")";
  f.series.push_back(means_with_bars("R0", read_objective_stats(stats, "R0")));
  f.series.push_back(means_with_bars("R" + last, read_objective_stats(stats, "Rlast")));
  return f;
}

}  // namespace

Figure front_evolution_figure(const std::string& run_dir, int every, const std::string& title) {
  const int last = last_generation(run_dir);
  std::vector<int> chosen;
  for (int g = 0; g < last; g += every) chosen.push_back(g);
  chosen.push_back(last);
  Figure f;
  f.title = title;
  const int n = static_cast<int>(chosen.size());
  for (int k = 0; k < n; ++k) {
    Series s;
    s.label = "gen " + std::to_string(chosen[k]);
    s.points = front_of_generation(run_dir, chosen[k]);
    s.style = Series::kPointsAndLine;
    // The gradient's yellow end is too faint on white to stand for the last,
    // most important front; stop short of it.
    s.colour = sequential_colour(n == 1 ? 0.0 : 0.8 * k / (n - 1));
    f.series.push_back(std::move(s));
  }
  return f;
}

Figure experiment_figure(ExperimentFigure figure, const std::string& experiment_dir) {
  const fs::path dir(experiment_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(experiment_dir + ": no such experiment directory");
  switch (figure) {
    case ExperimentFigure::kUnions:
      return unions(dir);
    case ExperimentFigure::kRandomChromosomes:
      return random_chromosomes(dir);
    case ExperimentFigure::kRandomScenarios:
      break;
  }
  return random_scenarios(dir);
}

}  // namespace micro3d::report
