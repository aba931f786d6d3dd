#include "app/paper_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/paper_report.hpp"
#include "app/paper_videos.hpp"
#include "evolve/evolution_run.hpp"
#include "evolve/experiment_setup.hpp"
#include "evolve/front_union.hpp"
#include "evolve/parallel.hpp"
#include "evolve/pareto.hpp"
#include "evolve/run_files.hpp"
#include "evolve/run_yaml.hpp"
#include "report/experiment_figures.hpp"
#include "report/figure.hpp"
#include "report/front_files.hpp"
#include "sim/input_error.hpp"
#include "sim/rng.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct Scale {
  std::string experiment_file;  // the vultures' experiment
  int seeds = 0;
  int random_chromosomes = 0;
  int random_scenarios = 0;
  int every = 5;  // generations between plotted fronts
};

Scale scale_of(const std::string& name, const SimConfig& sim) {
  if (name == "full") return {sim.dir + "/experiments/paper-vultures.yaml", 10, 3750, 100, 5};
  if (name == "quick") return {sim.dir + "/experiments/quick.yaml", 2, 40, 6, 2};
  throw InputError("--scale '" + name + "': expected quick or full");
}

// Streams of the experiment's own generators, apart from every run's.
constexpr std::uint64_t kExperimentSeed = 2026;
constexpr std::uint64_t kRandomChromosomeStream = 1;

void say(const PaperExperimentOptions& o, const std::string& line) {
  if (!o.quiet) std::fprintf(stderr, "experiment: %s\n", line.c_str());
}

// One evolution run in `dir`: started, continued from its checkpoint, or
// left alone when finished.
void evolve_run(const SimConfig& sim, const std::string& experiment_file, std::uint64_t seed,
                const fs::path& dir, int threads, bool quiet) {
  const ExperimentSpec e = load_experiment(experiment_file);
  const MicroProblemSpec spec = make_problem_spec(sim, e, seed, threads);
  MicroProblem problem(spec);
  RunSettings s;
  s.dir = dir.string();
  s.generations = e.generations;
  s.resume = fs::exists(dir / "checkpoint.json");
  s.run_yaml = run_yaml_text(effective_config_yaml(sim, e, spec), seed, e.generations,
                             experiment_file, sim.dir);
  s.ga = {e.population, e.crossover_probability, e.mutation_probability};
  s.seed = seed;
  s.progress = !quiet;
  if (!s.resume) fs::create_directories(dir / "population");
  if (run_evolution(problem, s) == RunResult::kInterrupted)
    throw InputError(dir.string() + ": interrupted; run the same command again to continue");
}

std::vector<Individual> rank0(const fs::path& run, int generation) {
  std::vector<Individual> out;
  for (auto& ind : read_population_csv((run / generation_file_name(generation)).string(),
                                       {"damage_done", "survival"}))
    if (ind.rank == 0) out.push_back(std::move(ind));
  return out;
}

void write_points_csv(const fs::path& path, const std::vector<Individual>& set) {
  write_file_atomic(path.string(), population_csv(set, {"damage_done", "survival"}));
}

// Each genome scored on `scenarios` (their means), then mean and standard
// deviation over the genomes.
report::ObjectiveStats evaluate_stats(const SimConfig& sim, const ExperimentSpec& e,
                                      const std::vector<std::string>& scenarios,
                                      const std::vector<Genome>& genomes, int threads) {
  ExperimentSpec spec_e = e;
  // The training scenarios keep the runs' maps; others (random) are placed
  // from the experiment's own seed.
  if (scenarios != e.scenarios) spec_e.placements = Placements::kOnce;
  spec_e.scenarios = scenarios;
  MicroProblem problem(make_problem_spec(sim, spec_e, kExperimentSeed, threads));
  std::vector<double> out(2 * genomes.size());
  problem.evaluate(genomes, 0, out);
  return report::summarise_objectives(out);
}

void write_both(const report::Figure& f, const fs::path& base) {
  report::write_figure(f, base.string() + ".svg");
  report::write_figure(f, base.string() + ".png");
}

}  // namespace

void run_paper_experiment(const PaperExperimentOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const SimConfig sim = load_sim_config(resolve_config_dir(o.config_dir));
  const Scale scale = scale_of(o.scale, sim);
  const ExperimentSpec vultures = load_experiment(scale.experiment_file);
  const int threads = o.threads > 0 ? o.threads : default_thread_count();
  const fs::path out(o.out);
  for (const char* sub : {"runs", "fronts", "stats", "figures", "experiments"})
    fs::create_directories(out / sub);

  // 1. Vultures against the baseline zealots, one run per seed.
  std::vector<fs::path> runs;
  for (int seed = 1; seed <= scale.seeds; ++seed) {
    char name[32];
    std::snprintf(name, sizeof name, "vultures-seed-%02d", seed);
    runs.push_back(out / "runs" / name);
    say(o, std::string("run ") + name);
    evolve_run(sim, scale.experiment_file, seed, runs.back(), threads, o.quiet);
  }
  const int last = vultures.generations - 1;

  // 2. The unions of the first and last generations' fronts, and their non-dominated sets.
  std::vector<Individual> u0, ulast;
  for (const auto& r : runs) {
    for (auto& i : rank0(r, 0)) u0.push_back(i);
    for (auto& i : rank0(r, last)) ulast.push_back(i);
  }
  const std::vector<Individual> p0 = nondominated_set(u0), plast = nondominated_set(ulast);
  write_points_csv(out / "fronts" / "U0.csv", u0);
  write_points_csv(out / "fronts" / "Ulast.csv", ulast);
  write_points_csv(out / "fronts" / "P0.csv", p0);
  write_points_csv(out / "fronts" / "Plast.csv", plast);

  // 4. Zealots against the evolved vulture of P_last's bottom right (most damage done).
  const Individual& best = plast.back();
  const fs::path zealot_file = out / "experiments" / "zealots.yaml";
  {
    std::string bits(best.genome.size(), '0');
    for (std::size_t k = 0; k < bits.size(); ++k) bits[k] = best.genome[k] ? '1' : '0';
    const std::string yaml =
        "experiment:\n  name: paper-zealots\n  description: FZealots evolving against the evolved "
        "FVulture of the vultures' final front with the most damage done\n  evolving_side: "
        "opponent\n  scenarios: [clump-vs-clump, zealot-cloud, vulture-cloud]\n"
        "  fixed_controller: {chromosome: \"" +
        bits + "\"}\n" + "  placements: " + placements_name(vultures.placements) + "\n" +
        (vultures.placements == Placements::kShared
             ? "  placement_seed: " + std::to_string(vultures.placement_seed) + "\n"
             : std::string()) +
        (vultures.tick_limit > 0 ? "  tick_limit: " + std::to_string(vultures.tick_limit) + "\n"
                                 : std::string()) +
        "ga:\n  population: " + std::to_string(vultures.population) +
        "\n  generations: " + std::to_string(vultures.generations) +
        "\n  crossover_probability: " + exact_decimal(vultures.crossover_probability) +
        "\n  mutation_probability: " + exact_decimal(vultures.mutation_probability) + "\n";
    if (!fs::exists(zealot_file)) write_file_atomic(zealot_file.string(), yaml);
  }
  const fs::path zealots = out / "runs" / "zealots-seed-01";
  say(o, "run zealots-seed-01");
  evolve_run(sim, zealot_file.string(), 1, zealots, threads, o.quiet);

  // 5. and 6. Random chromosomes on the training and on random scenarios; P0 and P_last there.
  const fs::path stats_file = out / "stats" / "evaluations.json";
  if (!fs::exists(stats_file)) {
    say(o, "evaluating random chromosomes, P0 and P_last");
    Rng rng(derive_seed(kExperimentSeed, kRandomChromosomeStream));
    std::vector<Genome> random(scale.random_chromosomes, Genome(226));
    for (auto& g : random)
      for (auto& bit : g) bit = static_cast<std::uint8_t>(rng.next() >> 63);
    const std::vector<std::string> randoms(scale.random_scenarios, "random");
    auto genomes = [](const std::vector<Individual>& set) {
      std::vector<Genome> g;
      for (const auto& i : set) g.push_back(i.genome);
      return g;
    };
    const nlohmann::json json = {
        {"random_training", report::objective_stats_json(evaluate_stats(
                                sim, vultures, vultures.scenarios, random, threads))},
        {"random_random",
         report::objective_stats_json(evaluate_stats(sim, vultures, randoms, random, threads))},
        {"R0", report::objective_stats_json(
                   evaluate_stats(sim, vultures, randoms, genomes(p0), threads))},
        {"Rlast", report::objective_stats_json(
                      evaluate_stats(sim, vultures, randoms, genomes(plast), threads))}};
    write_file_atomic(stats_file.string(), json.dump(2) + "\n");
  }

  // Figures, drawn from the files just written (as `micro3d plot` would).
  const fs::path fig = out / "figures";
  write_both(report::front_evolution_figure(runs.front().string(), scale.every,
                                            "FVultures evolving against FZealots (seed 1)"),
             fig / "vultures-front-evolution");
  write_both(report::front_evolution_figure(zealots.string(), scale.every,
                                            "FZealots evolving against an evolved FVulture"),
             fig / "zealots-front-evolution");
  for (const std::string& kind : report::experiment_figure_kinds())
    write_both(report::experiment_figure(kind, out.string()), fig / kind);
  const std::string stats_path = stats_file.string();
  const report::ObjectiveStats rt = report::read_objective_stats(stats_path, "random_training"),
                               rr = report::read_objective_stats(stats_path, "random_random"),
                               r0 = report::read_objective_stats(stats_path, "R0"),
                               rl = report::read_objective_stats(stats_path, "Rlast");

  // 7. Replays of P_last's and the zealot run's members, and their videos.
  record_paper_videos(o, sim);

  // The report, numbers beside the paper's.
  PaperReport report;
  report.scale = o.scale;
  report.config_dir = sim.dir;
  report.experiment_file = scale.experiment_file;
  report.seeds = scale.seeds;
  report.generations = vultures.generations;
  report.population = vultures.population;
  // Time adds up over the invocations that finished (a killed one's is lost).
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const fs::path time_file = out / "stats" / "time.json";
  double before = 0;
  if (fs::exists(time_file)) {
    try {
      before = nlohmann::json::parse(read_file(time_file.string())).at("seconds").get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(time_file.string() + ": " + e.what());
    }
  }
  report.seconds = seconds;
  report.total_seconds = before + seconds;
  write_file_atomic(time_file.string(),
                    nlohmann::json{{"seconds", report.total_seconds}}.dump() + "\n");
  for (int k = 0; k < 2; ++k) {
    report.top[k] = plast.front().objectives[k];
    report.bottom_right[k] = best.objectives[k];
  }
  report.random_training = rt;
  report.random_random = rr;
  report.r0 = r0;
  report.rlast = rl;
  for (const GroupSpec& g : find_scenario(sim, "random").groups)
    (g.side == kPlayer ? report.random_scenario_vultures : report.random_scenario_zealots) +=
        g.count;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(out / "videos", ec))
    if (f.path().extension() == ".mp4") report.videos.push_back(f.path().filename().string());
  std::sort(report.videos.begin(), report.videos.end());
  write_file_atomic((out / "report.md").string(), paper_report_markdown(report));
  say(o, "report: " + (out / "report.md").string());
}

}  // namespace micro3d
