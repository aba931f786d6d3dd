#include "experiment/paper_statistics_stage.hpp"

#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "base/digest.hpp"
#include "base/yaml_reader.hpp"
#include "experiment/score_checkpoint.hpp"
#include "experiment/stage_counting.hpp"
#include "experiment/stage_fronts.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "report/objective_stats.hpp"
#include "rundir/progress.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// One of the stage's four evaluations: what is scored (for progress lines
// and its checkpoint's name) and on which scenarios (0: the training ones).
struct Scoring {
  std::string what;
  int random_scenarios = 0;
  Work kind = Work::kFrontSkirmishes;

  std::string where() const {
    return random_scenarios > 0 ? std::to_string(random_scenarios) + " random scenarios"
                                : std::string("the training scenarios");
  }
  // "scores-random-chromosomes-training.csv", "scores-P0-random-100.csv".
  std::string checkpoint_name() const {
    std::string name = "scores-" + what + "-";
    for (char& ch : name)
      if (ch == ' ') ch = '-';
    return name +
           (random_scenarios > 0 ? "random-" + std::to_string(random_scenarios) : "training") +
           ".csv";
  }
};

// What a checkpoint's scores were scored on: the genomes, the scenarios and
// seed, and the opponent's experiment file (the configuration itself is the
// directory's, checked by experiment.json).
std::uint64_t scoring_fingerprint(const ExperimentSpec& e, std::uint64_t seed, const Scoring& s,
                                  const std::vector<Genome>& genomes) {
  std::uint64_t h =
      fnv1a64("micro3d statistics scores 1\n" + s.what + "\n" + std::to_string(s.random_scenarios) +
              "\n" + std::to_string(seed) + "\n");
  h = fnv1a64(read_text_file(e.file), h);
  for (const Genome& g : genomes) {
    std::string bits(g.size() + 1, '\n');
    for (std::size_t k = 0; k < g.size(); ++k) bits[k] = g[k] ? '1' : '0';
    h = fnv1a64(bits, h);
  }
  return h;
}

// Each genome scored (their means over the scenarios), then mean and
// standard deviation over the genomes. Progress on stderr unless quiet; with
// a checkpoint directory, the scores kept there as they come
// (experiment/score_checkpoint.hpp), and those of an earlier, killed
// process taken up.
report::ObjectiveStats evaluate_stats(const SimConfig& sim, const ExperimentSpec& e,
                                      std::uint64_t statistics_seed, int threads,
                                      const std::vector<Genome>& genomes, const Scoring& s,
                                      StageWork& work, const StatisticsOptions& o) {
  const std::unique_ptr<MicroProblem> problem = make_micro_problem(
      sim, evaluation_problem_spec(sim, e, s.random_scenarios, statistics_seed, threads));
  std::vector<double> out(2 * genomes.size());
  std::optional<ScoreCheckpoint> checkpoint;
  std::size_t done = 0;
  if (!o.checkpoint_dir.empty()) {
    checkpoint.emplace(o.checkpoint_dir / s.checkpoint_name(),
                       scoring_fingerprint(e, statistics_seed, s, genomes), genomes.size());
    done = checkpoint->restore(out, [&](const std::string& line) {
      if (o.progress) std::fprintf(stderr, "statistics: %s\n", line.c_str());
    });
    if (done > 0 && o.progress)
      std::fprintf(stderr, "statistics: %s, on %s: %zu of %zu chromosomes kept from %s\n",
                   s.what.c_str(), s.where().c_str(), done, genomes.size(),
                   checkpoint->file().string().c_str());
  }
  std::optional<EvaluationProgress> progress;
  if (o.progress)
    progress.emplace("statistics: " + s.what + ", on " + s.where(), genomes.size(), done);
  if (done < genomes.size()) {
    evaluate_counted(*problem, std::span<const Genome>(genomes).subspan(done), 0,
                     std::span<double>(out).subspan(2 * done), s.kind, work, [&](std::size_t here) {
                       if (progress) progress->update(done + here);
                       if (checkpoint) checkpoint->save(done + here, out);
                     });
  }
  if (progress) progress->finish();
  return report::summarise_objectives(out);
}

StatisticsOptions statistics_options(const PaperContext& c) {
  return {!c.o.quiet, c.out / "stats"};
}

report::ObjectiveStats evaluate_stats(const PaperContext& c, const ExperimentSpec& e,
                                      const std::vector<Genome>& genomes, const Scoring& s,
                                      StageWork& work) {
  return evaluate_stats(c.sim, e, c.settings.statistics_seed, c.threads, genomes, s, work,
                        statistics_options(c));
}

std::vector<Genome> genomes_of(const std::vector<Individual>& set) {
  std::vector<Genome> g;
  for (const auto& i : set) g.push_back(i.genome);
  return g;
}

// The random chromosomes' two scorings, then P0's and P_last's.
Scoring random_scoring(int random_scenarios) {
  return {"random chromosomes", random_scenarios, Work::kRandomChromosomeSkirmishes};
}

void write_statistics(const PaperContext& c, const fs::path& runs_experiment, StageWork& work) {
  c.say("evaluating random chromosomes, P0 and P_last");
  const ExperimentSpec e = load_experiment(runs_experiment.string());
  const RandomChromosomeStats random = random_chromosome_stats(
      c.sim, e, c.settings, c.scale, c.threads, work, statistics_options(c));
  const std::vector<Genome> p0 = genomes_of(read_front(c.out / "fronts" / "P0.csv"));
  const std::vector<Genome> plast = genomes_of(read_front(c.out / "fronts" / "Plast.csv"));
  const int n = c.scale.random_scenarios;
  const Scoring r0{"P0", n, Work::kFrontSkirmishes}, rlast{"P_last", n, Work::kFrontSkirmishes};
  const nlohmann::json json = {
      {"random_training", report::objective_stats_json(random.training)},
      {"random_random", report::objective_stats_json(random.random)},
      {"R0", report::objective_stats_json(evaluate_stats(c, e, p0, r0, work))},
      {"Rlast", report::objective_stats_json(evaluate_stats(c, e, plast, rlast, work))}};
  write_file_atomically((c.out / "stats" / "evaluations.json").string(), json.dump(2) + "\n");
  // The stage's output is whole: its checkpoints have served.
  for (const Scoring& s : {random_scoring(0), random_scoring(n), r0, rlast})
    fs::remove(c.out / "stats" / s.checkpoint_name());
}

}  // namespace

RandomChromosomeStats random_chromosome_stats(const SimConfig& sim, const ExperimentSpec& e,
                                              const PaperSettings& settings,
                                              const PaperScale& scale, int threads, StageWork& work,
                                              const StatisticsOptions& o) {
  const std::vector<Genome> random = random_genomes(
      scale.random_chromosomes, experiment_genome_bits(sim, e), settings.statistics_seed);
  return {
      evaluate_stats(sim, e, settings.statistics_seed, threads, random, random_scoring(0), work, o),
      evaluate_stats(sim, e, settings.statistics_seed, threads, random,
                     random_scoring(scale.random_scenarios), work, o)};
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
