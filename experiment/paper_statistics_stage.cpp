#include "experiment/paper_statistics_stage.hpp"

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "experiment/stage_counting.hpp"
#include "experiment/stage_fronts.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "report/objective_stats.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Each genome scored (their means over the scenarios), then mean and
// standard deviation over the genomes; progress on stderr as "LABEL: ..."
// when `label` is not empty.
report::ObjectiveStats evaluate_stats(const SimConfig& sim, const ExperimentSpec& e,
                                      std::uint64_t statistics_seed, int threads,
                                      int random_scenarios, const std::vector<Genome>& genomes,
                                      Work kind, StageWork& work, const std::string& label) {
  const std::unique_ptr<MicroProblem> problem = make_micro_problem(
      sim, evaluation_problem_spec(sim, e, random_scenarios, statistics_seed, threads));
  std::vector<double> out(2 * genomes.size());
  std::optional<EvaluationProgress> progress;
  if (!label.empty()) progress.emplace(label, genomes.size());
  evaluate_counted(*problem, genomes, 0, out, kind, work, progress ? &*progress : nullptr);
  return report::summarise_objectives(out);
}

// "statistics: WHAT, on WHERE", or nothing when quiet.
std::string progress_label(bool show, const std::string& what, int random_scenarios) {
  if (!show) return {};
  return "statistics: " + what + ", on " +
         (random_scenarios > 0 ? std::to_string(random_scenarios) + " random scenarios"
                               : std::string("the training scenarios"));
}

report::ObjectiveStats evaluate_stats(const PaperContext& c, const ExperimentSpec& e,
                                      int random_scenarios, const std::vector<Genome>& genomes,
                                      const std::string& what, StageWork& work) {
  return evaluate_stats(c.sim, e, c.settings.statistics_seed, c.threads, random_scenarios, genomes,
                        Work::kFrontSkirmishes, work,
                        progress_label(!c.o.quiet, what, random_scenarios));
}

std::vector<Genome> genomes_of(const std::vector<Individual>& set) {
  std::vector<Genome> g;
  for (const auto& i : set) g.push_back(i.genome);
  return g;
}

void write_statistics(const PaperContext& c, const fs::path& runs_experiment, StageWork& work) {
  c.say("evaluating random chromosomes, P0 and P_last");
  const ExperimentSpec e = load_experiment(runs_experiment.string());
  const RandomChromosomeStats random =
      random_chromosome_stats(c.sim, e, c.settings, c.scale, c.threads, work, !c.o.quiet);
  const std::vector<Genome> p0 = genomes_of(read_front(c.out / "fronts" / "P0.csv"));
  const std::vector<Genome> plast = genomes_of(read_front(c.out / "fronts" / "Plast.csv"));
  const int n = c.scale.random_scenarios;
  const nlohmann::json json = {
      {"random_training", report::objective_stats_json(random.training)},
      {"random_random", report::objective_stats_json(random.random)},
      {"R0", report::objective_stats_json(evaluate_stats(c, e, n, p0, "P0", work))},
      {"Rlast", report::objective_stats_json(evaluate_stats(c, e, n, plast, "P_last", work))}};
  write_file_atomically((c.out / "stats" / "evaluations.json").string(), json.dump(2) + "\n");
}

}  // namespace

RandomChromosomeStats random_chromosome_stats(const SimConfig& sim, const ExperimentSpec& e,
                                              const PaperSettings& settings,
                                              const PaperScale& scale, int threads, StageWork& work,
                                              bool show_progress) {
  const std::vector<Genome> random = random_genomes(
      scale.random_chromosomes, experiment_genome_bits(sim, e), settings.statistics_seed);
  const std::string what = "random chromosomes";
  return {evaluate_stats(sim, e, settings.statistics_seed, threads, 0, random,
                         Work::kRandomChromosomeSkirmishes, work,
                         progress_label(show_progress, what, 0)),
          evaluate_stats(sim, e, settings.statistics_seed, threads, scale.random_scenarios, random,
                         Work::kRandomChromosomeSkirmishes, work,
                         progress_label(show_progress, what, scale.random_scenarios))};
}

Stage statistics_stage(const PaperContext& c, const fs::path& runs_experiment) {
  const fs::path fronts = c.out / "fronts";
  return {StageKind::kStatistics,
          "statistics",
          {fronts / "P0.csv", fronts / "Plast.csv"},
          {c.out / "stats" / "evaluations.json"},
          [&c, runs_experiment](StageWork& work) { write_statistics(c, runs_experiment, work); }};
}

}  // namespace micro3d
