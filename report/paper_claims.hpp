#pragma once
// The paper's eight claims (issue 16, docs/RESULTS.md), scored from the files
// of one `micro3d experiment paper` directory: each claim's figures and
// whether its target is met. The targets are the paper's numbers read as
// thresholds; they are constants here because they are the paper's, not a
// setting (changing one changes what "reproduces the paper" means).
//
//   C1 the first vulture run against the baseline trades damage for survival:
//      at least 3 distinct front points; its most-damage member's survival <= 0.8
//   C2 the top of P_last: damage >= 0.85 at survival >= 0.97
//   C3 the bottom right of P_last: damage >= 0.97, and P_last has >= 3 distinct points
//   C4 random chromosomes on the training maps flee: damage <= 0.15, survival >= 0.8
//   C5 random chromosomes on random scenarios: survival > 1 - damage
//   C6 R_last: damage > 0.5 and survival > 0.5
//   C7 R_last - R0: >= +2 zealots destroyed and >= +0.5 vultures surviving
//   C8 the zealot run does significant damage but never kills all the
//      vultures: most damage >= 0.3 and every member's damage < 1.0
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace micro3d::report {

constexpr int kClaimCount = 8;

// A named number a claim is judged on (a column of sweep.csv).
struct ClaimFigure {
  std::string name;  // e.g. "c2_top_damage"
  double value = 0;
};

struct PaperClaims {
  // The claims scored (every one for an experiment directory; C4 and C5 for
  // random chromosomes alone). `met` is false for one not measured.
  std::array<bool, kClaimCount> measured{};
  std::array<bool, kClaimCount> met{};
  std::vector<ClaimFigure> figures;  // the measured claims' ones, in claim_figure_names' order
  int met_count() const;
};

// The names of every claim's figures, in order, and the claim (0-based) a
// figure belongs to.
const std::vector<std::string>& claim_figure_names();
int figure_claim(const std::string& figure);
// "C1".."C8" and a line saying what each asks.
std::string claim_name(int claim);
std::string claim_target(int claim);
// A claim's figures as a table cell reads them, three decimals: C1 "4 pts,
// 0.778" (points, the most-damage member's survival), C2 "0.733", C3
// "1.000, 4 pts", C4 to C6 "(damage, survival)", C7 "+2.3, -0.75" (zealots,
// vultures), C8 "0.556". Empty when the claim was not measured.
std::string claim_figures_text(const PaperClaims& claims, int claim);

// Scores the experiment directory `dir` (its runs/, fronts/ and
// stats/evaluations.json). `zealots` and `vultures` are the units of each
// side in the random scenario, which turn R_last - R0 into units' worth of
// hit points. InputError when a file is missing or malformed.
PaperClaims score_paper_claims(const std::string& dir, int zealots, int vultures);

// C4 and C5 alone, from the random chromosomes' statistics on the training
// maps and on the random scenarios (a `random-chromosomes` sweep cell), by
// the same tests as score_paper_claims.
struct ObjectiveStats;
PaperClaims score_random_chromosome_claims(const ObjectiveStats& training,
                                           const ObjectiveStats& random);

nlohmann::json paper_claims_json(const PaperClaims& claims);
PaperClaims paper_claims_from_json(const nlohmann::json& json, const std::string& name);

}  // namespace micro3d::report
