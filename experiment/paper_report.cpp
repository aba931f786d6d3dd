#include "experiment/paper_report.hpp"

#include <cstdio>

namespace micro3d {
namespace {

std::string format(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string stats_cell(const report::ObjectiveStats& s) {
  return format("%.3f +- %.3f, ", s.mean[0], s.std[0]) +
         format("%.3f +- %.3f", s.mean[1], s.std[1]);
}

// What ran: the chain's stages, each with its opponent.
std::string stages_section(const PaperReport& r) {
  std::string md = "## Stages (opponent chain: " + r.chain + ")\n\n";
  md += "| stage | runs | experiment | against |\n|---|---|---|---|\n";
  for (const PaperStage& s : r.stages)
    md += "| " + s.what + " | `" + s.runs + "` | `" + s.experiment + "` | " + s.opponent + " |\n";
  md +=
      "\nP0, P_last, the random chromosomes, R0 and R_last are all against the opponent the "
      "vulture runs of P0 and P_last were evolved against: " +
      r.statistics_opponent + ".\n\n";
  return md;
}

// The paper's eight claims, each met or not, with its figures (claims.json).
std::string claims_section(const PaperReport& r) {
  std::string md = "## The paper's claims: " + std::to_string(r.claims.met_count()) + " of " +
                   std::to_string(report::kClaimCount) + " met\n\n";
  md += "| claim | target | met |\n|---|---|---|\n";
  for (int k = 0; k < report::kClaimCount; ++k)
    md += "| " + report::claim_name(k) + " | " + report::claim_target(k) + " | " +
          (r.claims.met[k] ? "yes" : "no") + " |\n";
  md += "\nFigures (docs/SWEEP.md, \"The claims\"):";
  for (std::size_t k = 0; k < r.claims.figures.size(); ++k)
    md += " `" + r.claims.figures[k].name + "` " + format("%.3f", r.claims.figures[k].value, 0) +
          (k + 1 < r.claims.figures.size() ? "," : ".");
  md += "\n\n";
  return md;
}

// The commands that recompute this report's numbers, one skirmish at a time
// as the experiment scored them (docs/EXPERIMENT.md).
std::string checking_section(const PaperReport& r) {
  const std::string common = " --experiment " + r.experiment_file + " --config-dir " + r.config_dir;
  const std::string seed = " --seed " + std::to_string(r.statistics_seed);
  const std::string random = " --scenarios random:" + std::to_string(r.random_scenarios);
  const std::string n = std::to_string(r.random_training.count);
  std::string md = "## Checking the numbers\n\n";
  md += "Each line prints one row's statistics with `micro3d evaluate` (add `--csv FILE` for ";
  md += "every chromosome's objectives):\n\n```\n";
  md += "micro3d evaluate --random " + n + seed + " --scenarios training" + common + " --json\n";
  md += "micro3d evaluate --random " + n + seed + random + common + " --json\n";
  md +=
      "micro3d evaluate --front " + r.out + "/fronts/P0.csv" + seed + random + common + " --json\n";
  md += "micro3d evaluate --front " + r.out + "/fronts/Plast.csv" + seed + random + common +
        " --json\n";
  md += "micro3d evaluate --front " + r.out + "/fronts/Plast.csv --scenarios training" + common +
        " --csv plast.csv\n```\n\n";
  md += "The last writes each member of P_last with the objectives `fronts/Plast.csv` holds.\n\n";
  return md;
}

// The paper's words on behaviour beside this run's replays' (the medians
// of docs/BEHAVIOUR.md's metrics over each folder's replays).
std::string behaviour_section(const PaperReport& r) {
  if (r.behaviour.empty()) return "";
  std::string md = "## Behaviour in the replays\n\n";
  md +=
      "The paper: evolved fvultures learn \"kiting (or kiting-like) behavior\"; \"the opponent "
      "fzealots tend to favor tight circling on a plane, sticking close together while the "
      "fvultures are more dispersed, tend to change altitude more frequently\". Measured on this "
      "run's replays (docs/BEHAVIOUR.md; `micro3d replay summary` prints the same), medians "
      "over each folder's replays; tight turns: the share of moving unit-ticks on a circle "
      "inside the unit's own weapon range.\n\n";
  md +=
      "| replays | side | labels | turning (rad/s) | tight turns | climb reversals a minute | "
      "spread | altitude spread |\n|---|---|---|---|---|---|---|---|\n";
  for (const PaperBehaviour& b : r.behaviour)
    for (const replay::SideSummary& s : b.sides)
      md += "| `" + b.folder + "` (" + std::to_string(s.replays) + ") | " + s.composition + " | " +
            replay::label_counts(s) + " | " +
            format("%.2f | %.2f", s.turn_rate, s.tight_turn_share) + " | " +
            format("%.1f | %.0f", s.climb_reversals, s.spread) + " | " +
            format("%.0f", s.altitude_spread, 0) + " |\n";
  return md + "\n";
}

}  // namespace

std::string paper_report_markdown(const PaperReport& r) {
  const std::string last = std::to_string(r.generations - 1);
  std::string md =
      "# micro3d: the paper's experiments (" + r.scale + " scale, " + r.chain + " chain)\n\n";
  md += "- program: micro3d " MICRO3D_VERSION "\n";
  md += "- configuration: `" + r.config_dir + "` (world, units, scenarios, baseline); the " +
        "vulture runs' experiment `" + r.experiment_file + "`\n";
  md += "- opponent chain: " + r.chain +
        " (configs/experiments/paper.yaml, `--chain`; stages below)\n";
  md += "- runs: seeds 1.." + std::to_string(r.seeds) + ", population " +
        std::to_string(r.population) + ", " + std::to_string(r.generations) +
        " generations; the zealot run, seed 1\n";
  md += format("- time: %.0f s (%.1f min) over the invocations that ran a stage, ", r.total_seconds,
               r.total_seconds / 60) +
        format("%.0f s in this one (%.0f%% of it); stage by stage in `stats/stages.json`\n\n",
               r.seconds, r.total_seconds > 0 ? 100 * r.seconds / r.total_seconds : 100);
  md +=
      "Numbers are (damage done, survival), each a mean over scenarios in [0, 1]; "
      "statistics are mean +- sample standard deviation.\n\n";
  md += "| quantity | this run | paper |\n|---|---|---|\n";
  md += "| top of P" + last + " (most survival) | " + format("%.3f, %.3f", r.top[0], r.top[1]) +
        " | 0.87, 1.0 |\n";
  md += "| bottom right of P" + last + " (most damage done) | " +
        format("%.3f, %.3f", r.bottom_right[0], r.bottom_right[1]) + " | 0.99, 0.32 |\n";
  md += "| random chromosomes, training scenarios (n = " + std::to_string(r.random_training.count) +
        ") | " + stats_cell(r.random_training) + " | little damage done, little if any taken |\n";
  md += "| random chromosomes, random scenarios (n = " + std::to_string(r.random_random.count) +
        ") | " + stats_cell(r.random_random) +
        " | near the centre; a little less damage taken than done |\n";
  md += "| R0: P0 on random scenarios (n = " + std::to_string(r.r0.count) + ") | " +
        stats_cell(r.r0) + " | |\n";
  md += "| R" + last + ": P" + last + " on random scenarios (n = " + std::to_string(r.rlast.count) +
        ") | " + stats_cell(r.rlast) + " | |\n";
  // Objectives are fractions of hit points: times the units on each side
  // they read as units' worth of hit points, the paper's comparison.
  const double zealots = (r.rlast.mean[0] - r.r0.mean[0]) * r.random_scenario_zealots;
  const double vultures = (r.rlast.mean[1] - r.r0.mean[1]) * r.random_scenario_vultures;
  md += "| R" + last + " - R0, in units' worth of hit points | " +
        format("%+.1f zealots destroyed, %+.1f vultures surviving", zealots, vultures) +
        " | about +3 zealots, +1 vulture |\n\n";
  md += claims_section(r);
  md += behaviour_section(r);
  md += stages_section(r);
  md += checking_section(r);
  md += "## Figures\n\n";
  const std::string every = "FVultures evolving against the baseline FZealots (seed 1, every " +
                            std::to_string(r.plot_every) + " generations)";
  const char* figures[][2] = {
      {"vultures-front-evolution", every.c_str()},
      {"zealots-front-evolution", "FZealots evolving against an evolved FVulture"},
      {"unions", "U0 and U_last, with P0 and P_last"},
      {"random-chromosomes", "random chromosomes: means, half-standard-deviation bars"},
      {"random-scenarios", "R0 and R_last on random scenarios"}};
  for (const auto& f : figures) md += std::string("![") + f[1] + "](figures/" + f[0] + ".png)\n\n";
  md +=
      "SVG beside each PNG. Fronts: `fronts/U0.csv`, `Ulast.csv`, `P0.csv`, `Plast.csv`; "
      "statistics: `stats/evaluations.json`; replays: `replays/`.\n";
  if (!r.videos.empty()) {
    md += "\n## Videos\n\n";
    for (const auto& v : r.videos) md += "- `videos/" + v + "`\n";
  }
  return md;
}

}  // namespace micro3d
