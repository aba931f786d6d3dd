#include "report/paper_claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "base/input_error.hpp"
#include "report/front_files.hpp"
#include "report/objective_stats.hpp"

namespace micro3d::report {
namespace {

namespace fs = std::filesystem;

// The paper's thresholds (the header says why they are not configuration).
constexpr double kTopSurvival = 0.97;  // "the top": survival of 1.0, to within a unit's scratch
constexpr double kTopDamage = 0.85;    // P74's top (0.87, 1.0)
constexpr double kBottomRightDamage = 0.97;  // P74's bottom right (0.99, 0.32)
constexpr int kTradeOffPoints = 3;           // a front, not a point
constexpr double kFirstRunSurvival = 0.8;    // "taking significant damage"
constexpr double kFleeDamage = 0.15, kFleeSurvival = 0.8;
constexpr double kMajority = 0.5;
constexpr double kMoreZealots = 2, kMoreVultures = 0.5;  // "about 3 more", "about 1 more"
constexpr double kSignificantDamage = 0.3;

const std::vector<std::string> kFigureNames = {"c1_points",     "c1_most_damage_survival",
                                               "c2_top_damage", "c3_most_damage",
                                               "c3_points",     "c4_damage",
                                               "c4_survival",   "c5_damage",
                                               "c5_survival",   "c6_damage",
                                               "c6_survival",   "c7_zealots",
                                               "c7_vultures",   "c8_most_damage"};

// The most damage done, ties to the most survival; (0, 0) for no points.
Point most_damage(const std::vector<Point>& points) {
  Point best{-1, -1};
  for (const Point& p : points)
    if (p.first > best.first || (p.first == best.first && p.second > best.second)) best = p;
  return points.empty() ? Point{0, 0} : best;
}

// The most damage done among points with survival >= kTopSurvival; 0 if none.
double top_damage(const std::vector<Point>& points) {
  double best = 0;
  for (const Point& p : points)
    if (p.second >= kTopSurvival) best = std::max(best, p.first);
  return best;
}

// The final front of a run directory, as distinct non-dominated points.
std::vector<Point> final_front(const fs::path& run) {
  return nondominated(front_of_generation(run.string(), last_generation(run.string())));
}

bool flee_met(const ObjectiveStats& training) {
  return training.mean[0] <= kFleeDamage && training.mean[1] >= kFleeSurvival;
}

bool centre_met(const ObjectiveStats& random) {
  return random.mean[1] > 1 - random.mean[0];
}

}  // namespace

int figure_claim(const std::string& figure) {
  // Every name is "cN_...", N of 1 to 8.
  if (figure.size() < 3 || figure[0] != 'c' || figure[2] != '_' || figure[1] < '1' ||
      figure[1] > '8')
    throw std::logic_error("not a claim's figure: " + figure);
  return figure[1] - '1';
}

int PaperClaims::met_count() const {
  return static_cast<int>(std::count(met.begin(), met.end(), true));
}

const std::vector<std::string>& claim_figure_names() {
  return kFigureNames;
}

std::string claim_name(int claim) {
  std::string name(1, 'C');  // not "C" + ...: GCC 12 warns falsely (-Wrestrict) on that
  name += std::to_string(claim + 1);
  return name;
}

std::string claim_target(int claim) {
  static const char* kTargets[kClaimCount] = {
      "first run against the baseline: >= 3 distinct front points, its most-damage member's "
      "survival <= 0.8",
      "top of P_last: damage >= 0.85 at survival >= 0.97",
      "bottom right of P_last: damage >= 0.97, and P_last has >= 3 distinct points",
      "random chromosomes on the training maps flee: damage <= 0.15, survival >= 0.8",
      "random chromosomes on random scenarios: survival > 1 - damage",
      "R_last: damage > 0.5 and survival > 0.5",
      "R_last - R0: >= +2 zealots destroyed and >= +0.5 vultures surviving",
      "zealot run: most damage >= 0.3, and every member's damage < 1.0"};
  return kTargets[claim];
}

std::string claim_figures_text(const PaperClaims& claims, int claim) {
  if (!claims.measured[claim]) return "";
  auto figure = [&](const std::string& name) {
    for (const ClaimFigure& f : claims.figures)
      if (f.name == name) return f.value;
    throw std::logic_error("claims without their figure " + name);
  };
  auto fixed = [](const char* pattern, double a, double b = 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, pattern, a, b);
    return std::string(buf);
  };
  auto points = [](double n) {
    const long k = std::lround(n);
    return std::to_string(k) + (k == 1 ? " pt" : " pts");
  };
  switch (claim) {
    case 0:
      return points(figure("c1_points")) + fixed(", %.3f", figure("c1_most_damage_survival"));
    case 1:
      return fixed("%.3f", figure("c2_top_damage"));
    case 2:
      return fixed("%.3f, ", figure("c3_most_damage")) + points(figure("c3_points"));
    case 3:
      return fixed("(%.3f, %.3f)", figure("c4_damage"), figure("c4_survival"));
    case 4:
      return fixed("(%.3f, %.3f)", figure("c5_damage"), figure("c5_survival"));
    case 5:
      return fixed("(%.3f, %.3f)", figure("c6_damage"), figure("c6_survival"));
    case 6:
      return fixed("%+.1f, %+.2f", figure("c7_zealots"), figure("c7_vultures"));
    case 7:
      return fixed("%.3f", figure("c8_most_damage"));
  }
  throw std::logic_error("no claim " + std::to_string(claim));
}

PaperClaims score_paper_claims(const std::string& dir, int zealots, int vultures) {
  const fs::path d(dir);
  // The first vulture run against the baseline: the paper chain's stage (a),
  // or the baseline chain's seed 1.
  fs::path first = d / "runs" / "vultures-baseline-seed-01";
  if (!fs::is_directory(first)) first = d / "runs" / "vultures-seed-01";
  const std::vector<Point> first_front = final_front(first);
  const std::vector<Point> plast =
      nondominated(read_objectives((d / "fronts" / "Plast.csv").string()));
  const std::vector<Point> zealot_front = final_front(d / "runs" / "zealots-seed-01");
  const std::string stats = (d / "stats" / "evaluations.json").string();
  const ObjectiveStats training = read_objective_stats(stats, "random_training");
  const ObjectiveStats random = read_objective_stats(stats, "random_random");
  const ObjectiveStats r0 = read_objective_stats(stats, "R0");
  const ObjectiveStats rlast = read_objective_stats(stats, "Rlast");

  const Point first_best = most_damage(first_front);
  const Point plast_best = most_damage(plast);
  const double c2 = top_damage(plast);
  const double more_zealots = (rlast.mean[0] - r0.mean[0]) * zealots;
  const double more_vultures = (rlast.mean[1] - r0.mean[1]) * vultures;
  const double zealot_best = most_damage(zealot_front).first;

  PaperClaims c;
  c.measured.fill(true);
  c.met[0] = static_cast<int>(first_front.size()) >= kTradeOffPoints &&
             first_best.second <= kFirstRunSurvival;
  c.met[1] = c2 >= kTopDamage;
  c.met[2] =
      plast_best.first >= kBottomRightDamage && static_cast<int>(plast.size()) >= kTradeOffPoints;
  c.met[3] = flee_met(training);
  c.met[4] = centre_met(random);
  c.met[5] = rlast.mean[0] > kMajority && rlast.mean[1] > kMajority;
  c.met[6] = more_zealots >= kMoreZealots && more_vultures >= kMoreVultures;
  c.met[7] = zealot_best >= kSignificantDamage && zealot_best < 1.0;
  const double values[] = {static_cast<double>(first_front.size()),
                           first_best.second,
                           c2,
                           plast_best.first,
                           static_cast<double>(plast.size()),
                           training.mean[0],
                           training.mean[1],
                           random.mean[0],
                           random.mean[1],
                           rlast.mean[0],
                           rlast.mean[1],
                           more_zealots,
                           more_vultures,
                           zealot_best};
  for (std::size_t k = 0; k < kFigureNames.size(); ++k)
    c.figures.push_back({kFigureNames[k], values[k]});
  return c;
}

PaperClaims score_random_chromosome_claims(const ObjectiveStats& training,
                                           const ObjectiveStats& random) {
  PaperClaims c;
  c.measured[3] = c.measured[4] = true;
  c.met[3] = flee_met(training);
  c.met[4] = centre_met(random);
  c.figures = {{"c4_damage", training.mean[0]},
               {"c4_survival", training.mean[1]},
               {"c5_damage", random.mean[0]},
               {"c5_survival", random.mean[1]}};
  return c;
}

// "met" holds the measured claims only, "figures" their figures only.
nlohmann::json paper_claims_json(const PaperClaims& claims) {
  nlohmann::json j;
  j["met_count"] = claims.met_count();
  j["met"] = nlohmann::json::object();
  for (int k = 0; k < kClaimCount; ++k)
    if (claims.measured[k]) j["met"][claim_name(k)] = claims.met[k];
  j["figures"] = nlohmann::json::object();
  for (const ClaimFigure& f : claims.figures) j["figures"][f.name] = f.value;
  return j;
}

PaperClaims paper_claims_from_json(const nlohmann::json& json, const std::string& name) {
  PaperClaims c;
  try {
    const nlohmann::json& met = json.at("met");
    for (int k = 0; k < kClaimCount; ++k) {
      c.measured[k] = met.contains(claim_name(k));
      if (c.measured[k]) c.met[k] = met.at(claim_name(k)).get<bool>();
    }
    for (const std::string& f : kFigureNames)
      if (c.measured[figure_claim(f)])
        c.figures.push_back({f, json.at("figures").at(f).get<double>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + ": " + e.what());
  }
  return c;
}

}  // namespace micro3d::report
