#include "experiment/coevolution_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

#include "base/atomic_file.hpp"
#include "experiment/coevolution_progress.hpp"
#include "experiment/coevolution_videos.hpp"
#include "experiment/stage_fronts.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

std::string f3(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

std::string seconds_text(double s) {
  if (s < 0) return "?";
  char t[32];
  std::snprintf(t, sizeof t, "%.1f s", s);
  return t;
}

std::string side_name(const std::string& group, int side) {
  if (group == "mixed") return side == 0 ? "mixed player" : "mixed opponent";
  return side == 0 ? "FVultures" : "FZealots";
}

std::string tick_text(int ticks) {
  return ticks > 0 ? std::to_string(ticks) : "world.yaml's";
}

void what_ran(const CoevolutionContext& c, double invocation, std::string& md) {
  const CoevolutionSpec& co = c.coevolution;
  md += "## What ran\n\n";
  md += "- program: micro3d " MICRO3D_VERSION ", `micro3d experiment coevolution --scale " +
        c.scale.name + "`, settings " + c.settings.file + "\n";
  md += "- co-evolution: " + co.file + ", seeds 1.." + std::to_string(c.scale.seeds) +
        ", populations " + std::to_string(co.sides[0].population) + " + " +
        std::to_string(co.sides[1].population) + ", " + std::to_string(co.generations) +
        " generations, opponents per side and generation: " + std::to_string(co.sample) +
        " sampled + " + std::to_string(co.hall_of_fame) + " from the hall of fame; scenarios";
  for (const auto& s : co.scenarios) md += " " + s;
  md += ", tick limit " + tick_text(co.tick_limit) + "\n";
  md += "- mixed sides: " + c.mixed.file + ", seed 1, populations " +
        std::to_string(c.mixed.sides[0].population) + " + " +
        std::to_string(c.mixed.sides[1].population) + ", " + std::to_string(c.mixed.generations) +
        " generations, tick limit " + tick_text(c.mixed.tick_limit) + "\n";
  md += "- one-sided references: " + c.scale.vultures + " (FVultures against the baseline, " +
        std::to_string(c.vultures.population) + " x " + std::to_string(c.vultures.generations) +
        ", tick limit " + tick_text(c.vultures.tick_limit) +
        "); experiments/zealots.yaml (FZealots against that run's member with the most damage "
        "done); " +
        c.scale.mixed_reference + " (the mixed player against the baseline mix, tick limit " +
        tick_text(c.mixed_reference.tick_limit) + ")\n";
  md += "- this invocation: " + seconds_text(invocation) +
        " (stages already done were skipped); stage by stage in `stats/stages.json`\n\n";
  md += "| run | what | wall time |\n|---|---|---|\n";
  for (int seed = 1; seed <= c.scale.seeds; ++seed)
    md += "| runs/" + c.coevolution_run(seed).filename().string() +
          " | FVultures and FZealots co-evolving | " +
          seconds_text(run_seconds(c.coevolution_run(seed) / "player" / "generations.csv")) +
          " |\n";
  md += "| runs/" + c.mixed_run().filename().string() + " | mixed sides co-evolving | " +
        seconds_text(run_seconds(c.mixed_run() / "player" / "generations.csv")) + " |\n";
  md += "| runs/vultures-seed-01 | one-sided FVultures vs the baseline | " +
        seconds_text(run_seconds(c.vulture_run() / "generations.csv")) + " |\n";
  md += "| runs/zealots-seed-01 | one-sided FZealots vs its most-damage FVulture | " +
        seconds_text(run_seconds(c.zealot_run() / "generations.csv")) + " |\n";
  md += "| runs/mixed-reference-seed-01 | one-sided mixed player vs the baseline mix | " +
        seconds_text(run_seconds(c.mixed_reference_run() / "generations.csv")) + " |\n\n";
}

void champions(const CoevolutionContext& c, std::string& md) {
  md += "## Final champions\n\n";
  md +=
      "The champion of a side is the knee of its last front (docs/COEVOLUTION.md, "
      "\"Champion\"); objectives as scored against that generation's opponents.\n\n";
  md += "| run | side | id | generation | damage done | survival |\n|---|---|---|---|---|---|\n";
  for (const fs::path& run : measured_runs(c)) {
    const CoevolutionResult r = read_coevolution_result(c, run);
    for (int side = 0; side < 2; ++side) {
      const Champion& ch = r.final_champion(side);
      md += "| runs/" + run.filename().string() + " | " +
            side_name(run == c.mixed_run() ? "mixed" : "", side) + " | " +
            std::to_string(ch.member.id) + " | " + std::to_string(ch.generation) + " | " +
            f3(ch.member.objectives[0]) + " | " + f3(ch.member.objectives[1]) + " |\n";
    }
  }
  md += "\n";
}

void progress(const CoevolutionContext& c, std::string& md) {
  md += "## Progress measures\n\n";
  md += "Each run's champions against each other (`micro3d coevolve-measures --every " +
        std::to_string(c.scale.measures_every) +
        "`): `ciao.csv` (CIAO, Cliff and Miller) and "
        "`master_tournament.csv` (Nolfi and Floreano). Figures:\n\n";
  for (const fs::path& run : measured_runs(c)) {
    const std::string name = run.filename().string();
    md += "- runs/" + name + "/ciao.csv, runs/" + name + "/master_tournament.csv";
    for (const std::string& fig : {"ciao-" + name, "master-" + name})
      if (fs::exists(c.out / "figures" / (fig + ".png")))
        md += "; [" + fig + "](figures/" + fig + ".svg) ([png](figures/" + fig + ".png))";
    md += "\n";
  }
  md += "\n";
}

void robustness(const CoevolutionContext& c, const std::vector<RobustnessRow>& rows,
                std::string& md) {
  md += "## Robustness\n\n";
  md +=
      "`robustness.csv`: each controller (the evaluated side) against fixed opponents, "
      "scored with evolution's own problem from the evaluated side's view: means over the "
      "co-evolution's training scenarios (its placements and tick limit, " +
      tick_text(c.coevolution.tick_limit) +
      " ticks; the mixed sides: " + tick_text(c.mixed.tick_limit) + ") and over " +
      std::to_string(c.scale.random_scenarios) +
      " random placements of the 'random' scenario (seed " +
      std::to_string(c.settings.statistics_seed) +
      "). The mixed sides have no random scenario of their composition: training scenarios "
      "only. *trained* marks the opponent a controller evolved against (a co-evolved "
      "champion: the other side's final champion of its own run).\n\n";
  md += "| evaluated | side | opponent | trained | scenarios | damage done | survival |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const RobustnessRow& r : rows)
    md += "| " + r.evaluated + " | " + side_name(r.group, r.side) + " | " + r.opponent + " | " +
          (r.trained_against ? "yes" : "") + " | " + r.scenarios + " | " + f3(r.damage_done) +
          " | " + f3(r.survival) + " |\n";
  md += "\n### Against the opponents a controller did not evolve against\n\n";
  md +=
      "Score: (damage done + survival) / 2 of a row; mean and worst over the rows of "
      "controllers of one kind whose opponent is not their training opponent.\n\n";
  md += "| side | kind | scenarios | controllers | rows | mean | worst |\n";
  md += "|---|---|---|---|---|---|---|\n";
  const std::vector<RobustnessSummary> sums = summarise_robustness(rows);
  for (const RobustnessSummary& s : sums)
    md += "| " + s.side_name + " | " +
          std::string(name_of(kControllerOriginNames, s.evaluated_kind)) + " | " + s.scenarios +
          " | " + std::to_string(s.controllers) + " | " + std::to_string(s.opponents) + " | " +
          f3(s.mean) + " | " + f3(s.worst) + " |\n";
  md += "\n### Is co-evolved micro more robust than one-sided micro?\n\n";
  int more = 0, less = 0, mixed_verdict = 0;
  for (const RobustnessSummary& co : sums) {
    if (co.evaluated_kind != ControllerOrigin::kCoevolved) continue;
    const auto one = std::find_if(sums.begin(), sums.end(), [&](const RobustnessSummary& s) {
      return s.evaluated_kind == ControllerOrigin::kOneSided && s.side_name == co.side_name &&
             s.scenarios == co.scenarios;
    });
    if (one == sums.end()) continue;
    const bool mean_better = co.mean > one->mean, worst_better = co.worst > one->worst;
    std::string verdict;
    if (mean_better && worst_better)
      verdict = "more robust", ++more;
    else if (!mean_better && !worst_better)
      verdict = "not more robust", ++less;
    else
      verdict = "neither clearly more nor less robust", ++mixed_verdict;
    md += "- " + co.side_name + ", " + co.scenarios + ": co-evolved mean " + f3(co.mean) +
          ", worst " + f3(co.worst) + "; one-sided mean " + f3(one->mean) + ", worst " +
          f3(one->worst) + ": co-evolved is **" + verdict + "**.\n";
  }
  md += "\nIn all, on these numbers co-evolved micro is more robust in " + std::to_string(more) +
        ", not more robust in " + std::to_string(less) + " and undecided in " +
        std::to_string(mixed_verdict) +
        " of the comparisons above. The opponent sets differ by construction (a co-evolved "
        "side meets the baseline and the one-sided runs' members; a one-sided side meets the "
        "co-evolved champions and, for FVultures, the zealot run evolved to beat it), and each "
        "one-sided side is a single run's single member";
  if (c.vultures.tick_limit != c.coevolution.tick_limit ||
      c.mixed_reference.tick_limit != c.mixed.tick_limit)
    md +=
        "; the one-sided runs evolved with another tick limit than the co-evolution's, "
        "whose tick limit the table uses (What ran)";
  if (c.scale.name != "full")
    md += "; at the " + c.scale.name +
          " scale the populations and generations are small, so this says little";
  md += ".\n\n";
}

void videos(const CoevolutionContext& c, std::string& md) {
  md += "## Replays and videos\n\n";
  md +=
      "- `replays/arms-race/` (index.json): runs/coevolution-seed-01's player champion "
      "against its opponent champion of the same generation, generations";
  const std::vector<int> gens = reel_generations(c.coevolution.generations - 1, c.scale.reel_every);
  for (int g : gens) md += " " + std::to_string(g);
  md += ", on " + c.scale.reel_scenario + "\n";
  md +=
      "- `replays/final/` (index.json): its final player champion against the baseline "
      "FZealots, the one-sided FZealot and the co-evolved FZealot champion\n";
  md +=
      "- `replays/mixed-final/` (index.json): runs/mixed-seed-01's final player champion "
      "against the baseline mix, the one-sided mixed member and the co-evolved mixed opponent "
      "champion, on " +
      c.mixed.scenarios.front() + "\n";
  for (const char* v : {"arms-race.mp4", "compare-final.mp4", "compare-mixed.mp4"})
    if (fs::exists(c.out / "videos" / v))
      md += std::string("- [videos/") + v + "](videos/" + v + ")\n";
  if (c.o.no_videos) md += "- videos: not rendered (--no-videos)\n";
  md += "\n";
}

void write_report(const CoevolutionContext& c, std::chrono::steady_clock::time_point start) {
  c.say("report.md");
  const double invocation =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string md = "# micro3d co-evolution experiment (" + c.scale.name + " scale)\n\n";
  what_ran(c, invocation, md);
  champions(c, md);
  progress(c, md);
  robustness(c, read_robustness_csv((c.out / "robustness.csv").string()), md);
  videos(c, md);
  write_file_atomically((c.out / "report.md").string(), md);
}

}  // namespace

std::vector<RobustnessSummary> summarise_robustness(const std::vector<RobustnessRow>& rows) {
  using Key =
      std::tuple<std::string, int, ControllerOrigin, std::string>;  // group, side, kind, set
  std::map<Key, std::vector<const RobustnessRow*>> by;
  std::vector<Key> order;
  for (const RobustnessRow& r : rows) {
    if (r.trained_against || r.evaluated_kind == ControllerOrigin::kBaseline) continue;
    const Key k{r.group, r.side, r.evaluated_kind, r.scenarios};
    if (!by.count(k)) order.push_back(k);
    by[k].push_back(&r);
  }
  std::vector<RobustnessSummary> out;
  for (const Key& k : order) {
    RobustnessSummary s;
    s.group = std::get<0>(k);
    s.side_name = side_name(s.group, std::get<1>(k));
    s.evaluated_kind = std::get<2>(k);
    s.scenarios = std::get<3>(k);
    std::vector<std::string> names;
    s.worst = 1e300;
    for (const RobustnessRow* r : by[k]) {
      const double score = (r->damage_done + r->survival) / 2;
      s.mean += score;
      s.worst = std::min(s.worst, score);
      if (std::find(names.begin(), names.end(), r->evaluated) == names.end())
        names.push_back(r->evaluated);
    }
    s.opponents = static_cast<int>(by[k].size());
    s.mean /= s.opponents;
    s.controllers = static_cast<int>(names.size());
    out.push_back(s);
  }
  return out;
}

Stage coevolution_report_stage(const CoevolutionContext& c,
                               std::chrono::steady_clock::time_point start) {
  Stage s{StageKind::kReport,
          "report",
          {c.out / "robustness.csv"},
          {c.out / "report.md"},
          [&c, start](StageWork&) { write_report(c, start); }};
  for (const fs::path& run : measured_runs(c)) {
    s.inputs.push_back(run / "master_tournament.csv");
    s.inputs.push_back(c.out / "figures" / ("ciao-" + run.filename().string() + ".png"));
  }
  for (const char* i : {"arms-race", "final", "mixed-final"})
    s.inputs.push_back(c.out / "replays" / i / "index.json");
  if (!c.o.no_videos)
    for (const char* v : {"arms-race.mp4", "compare-final.mp4", "compare-mixed.mp4"})
      s.inputs.push_back(c.out / "videos" / v);
  return s;
}

}  // namespace micro3d
