// `micro3d evaluate`: the scoring itself is evolution's (MicroProblem, built
// by micro/experiment_setup's evaluation_problem_spec, the function the
// paper experiment's statistics use too), so a number this prints is the
// number a run or the experiment wrote, bit for bit, for any thread count.
// This file only gathers the chromosomes, the experiment and the opponent.
#include "app/evaluate_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "experiment/recording_run.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/evaluation_batches.hpp"
#include "micro/experiment_setup.hpp"
#include "nsga2/parallel.hpp"
#include "report/objective_stats.hpp"
#include "rundir/progress.hpp"
#include "rundir/run_files.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct EvaluateOptions {
  std::string chromosomes, front;
  int random = 0;
  std::uint64_t seed = 1;
  bool seed_given = false;
  std::string scenarios;
  std::string experiment, opponent, opponent_member;
  int threads = 0;
  std::string csv;
  bool json = false;
  std::string config_dir;
};

// What to evaluate, on which experiment, with which seed and generation.
struct Inputs {
  SimConfig sim;
  ExperimentSpec experiment;
  std::uint64_t seed = 1;
  int generation = 0;  // a run's last, for every-generation placements
  std::vector<Genome> genomes;
  std::string what;  // where they came from: "random, seed 1" or a file, for the summary
};

// One 226-bit chromosome a line; blank lines and # comments are skipped.
std::vector<Genome> read_chromosome_file(const std::string& path) {
  std::istringstream in(read_file(path));
  std::vector<Genome> genomes;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") + 1 - first);
    try {
      genomes.push_back(parse_chromosome_blocks(line));
    } catch (const InputError& e) {
      throw InputError(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  if (genomes.empty()) throw InputError(path + ": no chromosomes");
  return genomes;
}

// Every row of a front or population file (the run files' CSV format).
std::vector<Genome> read_front_genomes(const std::string& path) {
  std::vector<Genome> genomes;
  for (const Individual& ind : read_population_csv(path, {"damage_done", "survival"})) {
    genomes.push_back(ind.genome);
  }
  if (genomes.empty()) throw InputError(path + ": no members");
  return genomes;
}

Inputs load_inputs(const EvaluateOptions& o) {
  Inputs in;
  const bool run_dir = !o.front.empty() && fs::is_directory(o.front);
  if (run_dir && o.experiment.empty()) {
    // The run's own experiment, configuration, seed and last generation,
    // checked unchanged since the run as `micro3d record` checks them.
    RecordableRun run = load_recordable_run(o.front, o.config_dir);
    in.sim = std::move(run.sim);
    in.experiment = std::move(run.experiment);
    in.seed = o.seed_given ? o.seed : run.seed;
    in.generation = run.generation;
  } else {
    in.sim = load_sim_config(resolve_config_dir(o.config_dir));
    in.experiment = load_experiment(
        o.experiment.empty() ? in.sim.dir + "/experiments/paper-vultures.yaml" : o.experiment);
    in.seed = o.seed;
  }
  if (!o.chromosomes.empty()) {
    in.genomes = read_chromosome_file(o.chromosomes);
    in.what = o.chromosomes;
    check_genome_lengths(in.genomes, experiment_genome_bits(in.sim, in.experiment), in.what);
  } else if (!o.front.empty()) {
    const std::string file = run_dir ? (fs::path(o.front) / "front.csv").string() : o.front;
    in.genomes = read_front_genomes(file);
    in.what = file;
    check_genome_lengths(in.genomes, experiment_genome_bits(in.sim, in.experiment), in.what);
  } else {
    in.genomes = random_genomes(o.random, experiment_genome_bits(in.sim, in.experiment), in.seed);
    in.what = "random, seed " + std::to_string(in.seed);
  }
  return in;
}

std::string opponent_text(const ExperimentSpec& e) {
  switch (e.fixed.kind) {
    case FixedController::Kind::kParams:
      return e.fixed.path;
    case FixedController::Kind::kChromosome:
      return "the fixed chromosome of " + e.file;
    case FixedController::Kind::kFront:
      return "member " + e.fixed.member + " of " + e.fixed.path;
    case FixedController::Kind::kBaseline:
      break;
  }
  return "the baseline controller";
}

// (damage done, survival) of each genome, with progress on stderr.
std::vector<double> evaluate_genomes(MicroProblem& problem, const std::vector<Genome>& genomes,
                                     int generation) {
  std::vector<double> values(2 * genomes.size());
  EvaluationProgress progress("evaluate", genomes.size());
  evaluate_in_batches(
      problem, genomes, values,
      [&](std::span<const Genome> g, std::span<double> out) {
        problem.evaluate(g, generation, out);
      },
      [&](std::size_t done) { progress.update(done); });
  progress.finish();
  return values;
}

std::string csv_text(const std::vector<Genome>& genomes, const std::vector<double>& values) {
  std::string text = "index,chromosome,damage_done,survival\n";
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    text += std::to_string(g) + ",";
    for (auto bit : genomes[g]) text += bit ? '1' : '0';
    text += "," + exact_decimal(values[2 * g]) + "," + exact_decimal(values[2 * g + 1]) + "\n";
  }
  return text;
}

void print_summary(const Inputs& in, int random_scenarios, const report::ObjectiveStats& s) {
  const ExperimentSpec& e = in.experiment;
  std::string maps;
  if (random_scenarios > 0) {
    maps = std::to_string(random_scenarios) + " random scenarios (seed " + std::to_string(in.seed) +
           ")";
  } else {
    maps = "the training scenarios of " + e.name + " (";
    for (std::size_t k = 0; k < e.scenarios.size(); ++k) maps += (k ? ", " : "") + e.scenarios[k];
    maps += ")";
  }
  std::printf("%d chromosomes (%s) as the %s side, on %s, against %s\n", s.count, in.what.c_str(),
              e.evolving_side == kPlayer ? "player" : "opponent", maps.c_str(),
              opponent_text(e).c_str());
  std::printf("  damage done %.4f +- %.4f  survival %.4f +- %.4f  (mean +- sample std)\n",
              s.mean[0], s.std[0], s.mean[1], s.std[1]);
}

void run_evaluate(const EvaluateOptions& o) {
  const int given = !o.chromosomes.empty() + !o.front.empty() + (o.random > 0);
  if (given != 1) throw InputError("give one of --chromosomes, --front or --random");
  if (!o.opponent_member.empty() && o.opponent.empty())
    throw InputError("--opponent-member needs --opponent (a front file or run directory)");
  const int random_scenarios = evaluation_scenario_count(o.scenarios);
  if (!o.csv.empty()) require_writable_location(o.csv);
  Inputs in = load_inputs(o);
  // --opponent replaces the experiment's fixed controller, read by the loader
  // the experiment file's fixed_controller uses (and simulate --opponent).
  replace_fixed_controller(in.experiment, o.opponent, o.opponent_member);
  const int threads = o.threads > 0 ? o.threads : default_thread_count();
  const std::unique_ptr<MicroProblem> problem = make_micro_problem(
      in.sim, evaluation_problem_spec(in.sim, in.experiment, random_scenarios, in.seed, threads));
  const std::vector<double> values = evaluate_genomes(*problem, in.genomes, in.generation);
  if (!o.csv.empty()) write_file_atomically(o.csv, csv_text(in.genomes, values));
  const report::ObjectiveStats stats = report::summarise_objectives(values);
  if (o.json)
    std::cout << report::objective_stats_json(stats).dump() << "\n";
  else
    print_summary(in, random_scenarios, stats);
}

}  // namespace

void register_evaluate_command(CLI::App& parent) {
  auto opt = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "evaluate",
      "Score chromosomes (a file of them, a front, or seeded random ones) on an experiment's "
      "training scenarios or on random scenarios, against its fixed controller or another; "
      "exactly as evolution and `experiment paper` score them");
  cmd->add_option("--chromosomes", opt->chromosomes,
                  "File of " + std::to_string(kChromosomeBits) +
                      "-character 0/1 chromosomes, one a line (blank lines and # comments "
                      "allowed)");
  cmd->add_option("--front", opt->front,
                  "A run directory (its front.csv, with the run's own experiment, seed and "
                  "placements unless --experiment is given) or a front or population CSV file "
                  "(e.g. an experiment's fronts/Plast.csv): every row");
  cmd->add_option("--random", opt->random,
                  "N random chromosomes, every bit uniform: the top bits of successive draws of "
                  "xoshiro256** seeded with derive_seed(S, 1), the stream of a run's generation 0 "
                  "(so the first P are run seed S's initial population) and of `experiment "
                  "paper`'s random chromosomes when S is its statistics_seed")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", opt->seed,
                  "Seed S of the random chromosomes, of the random scenarios, and of the training "
                  "placements when the experiment does not share them (default 1; with --front "
                  "RUN_DIR the run's seed)")
      ->check(seed_validator())
      ->each([opt](const std::string&) { opt->seed_given = true; });
  cmd->add_option("--scenarios", opt->scenarios,
                  "training (the experiment's scenarios and placements, as its runs score genomes) "
                  "or random:N (N placements of the 'random' scenario, the k-th from stream "
                  "1000 + k of --seed, as `experiment paper`'s statistics)")
      ->required();
  cmd->add_option("--experiment", opt->experiment,
                  "Experiment file (default: configs/experiments/paper-vultures.yaml, or the run's "
                  "own with --front RUN_DIR)");
  cmd->add_option("--opponent", opt->opponent,
                  "The controller of the side the chromosomes do not play, instead of the "
                  "experiment's fixed controller: a parameter file as `simulate --opponent` takes "
                  "(explicit parameters or `chromosome: BITS`), or with --opponent-member a front "
                  "file or run directory");
  cmd->add_option("--opponent-member", opt->opponent_member,
                  "The member of the --opponent front: an id, most-damage-done or most-survival");
  cmd->add_option("--threads", opt->threads,
                  "Evaluation threads (default: all cores; results never depend on it)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--csv", opt->csv,
                  "Write index,chromosome,damage_done,survival, one row per chromosome (numbers "
                  "exact), to this file");
  cmd->add_flag("--json", opt->json,
                "Print {\"count\", \"damage_done\": {\"mean\", \"std\"}, \"survival\": {...}} "
                "(sample standard deviation) instead of the summary");
  add_config_dir_option(*cmd, opt->config_dir);
  cmd->footer(
      "Prints how many chromosomes were scored where and against what, and the mean and sample "
      "standard deviation of each objective (each chromosome's objectives being its means over "
      "the scenarios); on a terminal, a progress line. Exit codes: 0 done, 2 bad input (one line "
      "naming the file and line), 1 other failures.\n"
      "Examples (the last two are `experiment paper`'s random_training and Rlast at the full "
      "scale; its report.md prints them for its own directory):\n"
      "  micro3d evaluate --front runs/v1 --scenarios training --csv v1.csv\n"
      "  micro3d evaluate --random 3750 --seed 2026 --scenarios training --json\n"
      "  micro3d evaluate --front runs/paper/fronts/Plast.csv --seed 2026 --scenarios random:100 "
      "--json");
  cmd->callback([opt] { run_evaluate(*opt); });
}

}  // namespace micro3d
