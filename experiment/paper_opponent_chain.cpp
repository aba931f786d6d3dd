#include "experiment/paper_opponent_chain.hpp"

#include <functional>

#include "base/atomic_file.hpp"
#include "experiment/stage_evolution.hpp"
#include "experiment/stage_experiment.hpp"
#include "experiment/stage_fronts.hpp"
#include "micro/experiment_setup.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

const char* const kBaselineZealots = "the baseline FZealots";

// The chosen opponent of a generated experiment file, from a front file.
using Pick = std::function<Individual(const std::vector<Individual>&)>;
// The file's description, given that opponent.
using Describe = std::function<std::string(const Individual&)>;

struct StageExperiment {
  std::string file, name;  // experiments/FILE, its experiment name
  int evolving_side = 0;
  fs::path front;  // where the opponent comes from
  Pick pick;
  Describe describe;
};

// DIR/experiments/FILE from the front its opponent comes from.
Stage stage_experiment_stage(const PaperContext& c, const StageExperiment& e) {
  const fs::path path = c.out / "experiments" / e.file;
  return {StageKind::kFiles, "experiments/" + e.file, {e.front}, {path}, [&c, e, path](StageWork&) {
            const Individual opponent = e.pick(read_front(e.front));
            write_file_atomically(
                path.string(),
                stage_experiment_yaml(c.vultures, e.name, e.describe(opponent), e.evolving_side,
                                      opponent, member_label(opponent, e.front)));
          }};
}

// The member of a run's final front with the most damage done.
Individual most_damage(const std::vector<Individual>& front, const std::string& name) {
  return front_member(front, name, "most-damage-done");
}

std::string front_name(const fs::path& run) {
  return "runs/" + run.filename().string() + "/front.csv";
}

std::string runs_text(int seeds) {
  return seeds == 1 ? "runs/vultures-seed-01"
                    : "runs/vultures-seed-01 .. runs/" + run_name("vultures", seeds);
}

void add_vulture_runs(const PaperContext& c, ChainPlan& p) {
  for (int seed = 1; seed <= c.scale.seeds; ++seed) {
    p.runs.push_back(c.out / "runs" / run_name("vultures", seed));
    p.stages.push_back(evolution_stage(c, p.runs_experiment, seed, p.runs.back()));
  }
}

ChainPlan baseline_chain(const PaperContext& c) {
  ChainPlan p;
  p.runs_experiment = c.scale.experiment_file;
  add_vulture_runs(c, p);
  p.first = p.runs.front();
  p.stages.push_back(fronts_stage(c.out, p.runs, c.vultures.generations - 1));
  p.stages.push_back(stage_experiment_stage(
      c, {"zealots.yaml", "paper-zealots", 1, c.out / "fronts" / "Plast.csv",
          [](const std::vector<Individual>& plast) { return plast.back(); },  // by damage done
          [](const Individual&) {
            return std::string(
                "FZealots evolving against the evolved FVulture of the vultures' final front "
                "with the most damage done");
          }}));
  p.zealots = c.out / "runs" / run_name("zealots", 1);
  p.stages.push_back(evolution_stage(c, c.out / "experiments" / "zealots.yaml", 1, p.zealots));
  return p;
}

ChainPlan paper_chain(const PaperContext& c) {
  ChainPlan p;
  p.first = c.out / "runs" / run_name("vultures-baseline", 1);
  p.stages.push_back(evolution_stage(c, c.scale.experiment_file, 1, p.first));
  const std::string first_front = front_name(p.first);
  p.stages.push_back(stage_experiment_stage(
      c, {"zealots.yaml", "paper-zealots", 1, p.first / "front.csv",
          [first_front](const auto& front) { return most_damage(front, first_front); },
          [first_front](const Individual& m) {
            return "FZealots evolving against the FVulture with the most damage done, " +
                   member_text(m, first_front);
          }}));
  p.zealots = c.out / "runs" / run_name("zealots", 1);
  p.stages.push_back(evolution_stage(c, c.out / "experiments" / "zealots.yaml", 1, p.zealots));
  const std::string zealot_front = front_name(p.zealots);
  p.stages.push_back(stage_experiment_stage(
      c, {"vultures.yaml", "paper-vultures-vs-fzealot", 0, p.zealots / "front.csv",
          [zealot_front](const auto& front) { return most_damage(front, zealot_front); },
          [zealot_front](const Individual& m) {
            return "FVultures evolving against the FZealot with the most damage done, " +
                   member_text(m, zealot_front);
          }}));
  p.runs_experiment = c.out / "experiments" / "vultures.yaml";
  add_vulture_runs(c, p);
  p.stages.push_back(fronts_stage(c.out, p.runs, c.vultures.generations - 1));
  return p;
}

ChainDescription describe_baseline(const PaperContext& c, const ChainPlan& p) {
  const Individual best = read_front(c.out / "fronts" / "Plast.csv").back();
  const Unions u = read_unions(p.runs, c.vultures.generations - 1);
  const std::string best_front = "runs/" + run_name("vultures", seed_of(u, best)) + "/front.csv";
  return {{{"FVultures, seeds 1.." + std::to_string(c.scale.seeds), runs_text(c.scale.seeds),
            c.scale.experiment_file, kBaselineZealots},
           {"FZealots, seed 1", "runs/zealots-seed-01", "experiments/zealots.yaml",
            "the FVulture of fronts/Plast.csv with the most damage done, " +
                member_text(best, best_front)}},
          kBaselineZealots};
}

ChainDescription describe_paper(const PaperContext& c, const ChainPlan& p) {
  const std::string first_front = front_name(p.first), zealot_front = front_name(p.zealots);
  const std::string vulture_text =
      member_text(most_damage(read_front(p.first / "front.csv"), first_front), first_front);
  const std::string zealot_text =
      member_text(most_damage(read_front(p.zealots / "front.csv"), zealot_front), zealot_front);
  const std::string opponent = "the FZealot with the most damage done, " + zealot_text;
  return {{{"FVultures (the first experiment), seed 1", "runs/vultures-baseline-seed-01",
            c.scale.experiment_file, kBaselineZealots},
           {"FZealots, seed 1", "runs/zealots-seed-01", "experiments/zealots.yaml",
            "the FVulture with the most damage done, " + vulture_text},
           {"FVultures, seeds 1.." + std::to_string(c.scale.seeds), runs_text(c.scale.seeds),
            "experiments/vultures.yaml", opponent}},
          opponent};
}

}  // namespace

ChainPlan plan_chain(const PaperContext& c) {
  return c.chain == OpponentChain::kPaper ? paper_chain(c) : baseline_chain(c);
}

ChainDescription describe_chain(const PaperContext& c, const ChainPlan& plan) {
  return c.chain == OpponentChain::kPaper ? describe_paper(c, plan) : describe_baseline(c, plan);
}

}  // namespace micro3d
