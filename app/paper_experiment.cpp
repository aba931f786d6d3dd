#include "app/paper_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/paper_videos.hpp"
#include "evolve/evolution_run.hpp"
#include "evolve/experiment_setup.hpp"
#include "evolve/parallel.hpp"
#include "evolve/pareto.hpp"
#include "evolve/run_files.hpp"
#include "evolve/run_yaml.hpp"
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

// The members of `all` no other member dominates (maximising both), each
// objective vector once.
std::vector<Individual> nondominated_set(const std::vector<Individual>& all) {
  std::vector<Individual> out;
  for (const auto& a : all) {
    bool dominated = false, duplicate = false;
    for (const auto& b : all) dominated |= dominates(b.objectives.data(), a.objectives.data(), 2);
    for (const auto& o : out) duplicate |= o.objectives == a.objectives;
    if (!dominated && !duplicate) out.push_back(a);
  }
  std::sort(out.begin(), out.end(), [](const Individual& x, const Individual& y) {
    return x.objectives[0] < y.objectives[0];
  });
  return out;
}

std::vector<std::pair<double, double>> points(const std::vector<Individual>& set) {
  std::vector<std::pair<double, double>> p;
  for (const auto& i : set) p.emplace_back(i.objectives[0], i.objectives[1]);
  return p;
}

void write_points_csv(const fs::path& path, const std::vector<Individual>& set) {
  write_file_atomic(path.string(), population_csv(set, {"damage_done", "survival"}));
}

struct Stats {
  double mean[2] = {0, 0}, std[2] = {0, 0};
  int count = 0;
};

// Each genome scored on `scenarios` (their means), then mean and standard
// deviation over the genomes.
Stats evaluate_stats(const SimConfig& sim, const ExperimentSpec& e,
                     const std::vector<std::string>& scenarios, const std::vector<Genome>& genomes,
                     int threads) {
  ExperimentSpec spec_e = e;
  spec_e.scenarios = scenarios;
  MicroProblem problem(make_problem_spec(sim, spec_e, kExperimentSeed, threads));
  std::vector<double> out(2 * genomes.size());
  problem.evaluate(genomes, 0, out);
  Stats s;
  s.count = static_cast<int>(genomes.size());
  for (int k = 0; k < 2; ++k) {
    for (std::size_t g = 0; g < genomes.size(); ++g) s.mean[k] += out[2 * g + k];
    s.mean[k] /= genomes.size();
    for (std::size_t g = 0; g < genomes.size(); ++g)
      s.std[k] += (out[2 * g + k] - s.mean[k]) * (out[2 * g + k] - s.mean[k]);
    s.std[k] = genomes.size() > 1 ? std::sqrt(s.std[k] / (genomes.size() - 1)) : 0;
  }
  return s;
}

nlohmann::json stats_json(const Stats& s) {
  return {{"count", s.count},
          {"damage_done", {{"mean", s.mean[0]}, {"std", s.std[0]}}},
          {"survival", {{"mean", s.mean[1]}, {"std", s.std[1]}}}};
}

Stats read_stats(const nlohmann::json& all, const std::string& key, const fs::path& path) {
  Stats s;
  try {
    const nlohmann::json& j = all.at(key);
    s.count = j.at("count").get<int>();
    s.mean[0] = j.at("damage_done").at("mean").get<double>();
    s.std[0] = j.at("damage_done").at("std").get<double>();
    s.mean[1] = j.at("survival").at("mean").get<double>();
    s.std[1] = j.at("survival").at("std").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": '" + key + "': " + e.what());
  }
  return s;
}

report::Figure front_evolution(const fs::path& run, const std::string& title, int every) {
  report::Figure f;
  f.title = title;
  const int last = report::last_generation(run.string());
  std::vector<int> gens;
  for (int g = 0; g < last; g += every) gens.push_back(g);
  gens.push_back(last);
  for (std::size_t k = 0; k < gens.size(); ++k) {
    report::Series s;
    s.label = "gen " + std::to_string(gens[k]);
    s.points = report::front_of_generation(run.string(), gens[k]);
    s.style = report::Series::kPointsAndLine;
    s.colour = report::sequential_colour(gens.size() > 1 ? double(k) / (gens.size() - 1) : 1);
    f.series.push_back(s);
  }
  return f;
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
        bits + "\"}\n  placements: once\n" +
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
        {"random_training",
         stats_json(evaluate_stats(sim, vultures, vultures.scenarios, random, threads))},
        {"random_random", stats_json(evaluate_stats(sim, vultures, randoms, random, threads))},
        {"R0", stats_json(evaluate_stats(sim, vultures, randoms, genomes(p0), threads))},
        {"Rlast", stats_json(evaluate_stats(sim, vultures, randoms, genomes(plast), threads))}};
    write_file_atomic(stats_file.string(), json.dump(2) + "\n");
  }

  // Figures.
  const fs::path fig = out / "figures";
  write_both(
      front_evolution(runs.front(), "FVultures evolving against FZealots (seed 1)", scale.every),
      fig / "vultures-front-evolution");
  write_both(front_evolution(zealots, "FZealots evolving against an evolved FVulture", scale.every),
             fig / "zealots-front-evolution");
  {
    report::Figure f;
    f.title = "Union of fronts: generation 0 and the last, with their non-dominated sets";
    f.series.push_back({"U0", points(u0), report::Series::kPoints, {}, {}});
    f.series.push_back(
        {"U" + std::to_string(last), points(ulast), report::Series::kPoints, {}, {}});
    f.series.push_back({"P0", points(p0), report::Series::kLine, {}, {}});
    f.series.push_back({"P" + std::to_string(last), points(plast), report::Series::kLine, {}, {}});
    write_both(f, fig / "unions");
  }
  nlohmann::json all;
  try {
    all = nlohmann::json::parse(read_file(stats_file.string()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(stats_file.string() + ": " + e.what());
  }
  const Stats rt = read_stats(all, "random_training", stats_file),
              rr = read_stats(all, "random_random", stats_file),
              r0 = read_stats(all, "R0", stats_file), rl = read_stats(all, "Rlast", stats_file);
  {
    report::Figure f;
    f.title = "Random chromosomes: means with half-standard-deviation bars";
    f.series.push_back({"training scenarios",
                        {{rt.mean[0], rt.mean[1]}},
                        report::Series::kErrorBars,
                        {},
                        {{rt.std[0] / 2, rt.std[1] / 2}}});
    f.series.push_back({"random scenarios",
                        {{rr.mean[0], rr.mean[1]}},
                        report::Series::kErrorBars,
                        {},
                        {{rr.std[0] / 2, rr.std[1] / 2}}});
    write_both(f, fig / "random-chromosomes");
  }
  {
    report::Figure f;
    f.title = "P0 and P" + std::to_string(last) + " on random scenarios (R0, R" +
              std::to_string(last) + ")";
    f.series.push_back({"R0",
                        {{r0.mean[0], r0.mean[1]}},
                        report::Series::kErrorBars,
                        {},
                        {{r0.std[0] / 2, r0.std[1] / 2}}});
    f.series.push_back({"R" + std::to_string(last),
                        {{rl.mean[0], rl.mean[1]}},
                        report::Series::kErrorBars,
                        {},
                        {{rl.std[0] / 2, rl.std[1] / 2}}});
    write_both(f, fig / "random-scenarios");
  }

  // 7. Replays of P_last's and the zealot run's members, and their videos.
  record_paper_videos(o, sim);

  // The report, numbers beside the paper's.
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char buf[4096];
  std::snprintf(
      buf, sizeof buf,
      "# micro3d: the paper's experiments (%s scale)\n\n"
      "Program micro3d " MICRO3D_VERSION
      ", experiment `%s`, seeds 1..%d, %d generations of "
      "%d, this invocation %.0f s (stages already done were skipped).\n\n"
      "| quantity | this run | paper |\n|---|---|---|\n"
      "| top of P%d (most survival) | damage done %.3f, survival %.3f | 0.87, 1.0 |\n"
      "| bottom right of P%d (most damage done) | damage done %.3f, survival %.3f | 0.99, 0.32 "
      "|\n"
      "| random chromosomes, training scenarios (n = %d) | %.3f +- %.3f, %.3f +- %.3f | |\n"
      "| random chromosomes, random scenarios | %.3f +- %.3f, %.3f +- %.3f | |\n"
      "| R0: P0 on random scenarios | %.3f +- %.3f, %.3f +- %.3f | |\n"
      "| R%d: P%d on random scenarios | %.3f +- %.3f, %.3f +- %.3f | about 3 more zealots "
      "destroyed and 1 more vulture surviving than R0 |\n\n"
      "Figures: `figures/vultures-front-evolution`, `figures/zealots-front-evolution`, "
      "`figures/unions`, `figures/random-chromosomes`, `figures/random-scenarios` (.svg, .png). "
      "Fronts: `fronts/U0.csv`, `Ulast.csv`, `P0.csv`, `Plast.csv`; statistics: "
      "`stats/evaluations.json`.\n",
      o.scale.c_str(), scale.experiment_file.c_str(), scale.seeds, vultures.generations,
      vultures.population, seconds, last, plast.front().objectives[0], plast.front().objectives[1],
      last, best.objectives[0], best.objectives[1], rt.count, rt.mean[0], rt.std[0], rt.mean[1],
      rt.std[1], rr.mean[0], rr.std[0], rr.mean[1], rr.std[1], r0.mean[0], r0.std[0], r0.mean[1],
      r0.std[1], last, last, rl.mean[0], rl.std[0], rl.mean[1], rl.std[1]);
  write_file_atomic((out / "report.md").string(), buf);
  say(o, "report: " + (out / "report.md").string());
}

}  // namespace micro3d
