// The stages of `micro3d experiment paper` in order. The opponent chain
// (configs/experiments/paper.yaml, --chain) decides only which runs play
// whom; everything after the runs (unions, statistics, figures, replays,
// report) is the same code for both chains, reading the files the runs left.
#include "app/paper_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/paper_report.hpp"
#include "app/paper_videos.hpp"
#include "base/input_error.hpp"
#include "evolve/evolution_run.hpp"
#include "evolve/experiment_setup.hpp"
#include "evolve/parallel.hpp"
#include "evolve/run_directory.hpp"
#include "evolve/run_files.hpp"
#include "evolve/run_yaml.hpp"
#include "report/experiment_figures.hpp"
#include "report/figure.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// What every stage needs.
struct Context {
  const PaperExperimentOptions& o;
  const SimConfig& sim;
  const PaperSettings& settings;
  const PaperScale& scale;
  OpponentChain chain;
  fs::path out;
  int threads;
};

void say(const PaperExperimentOptions& o, const std::string& line) {
  if (!o.quiet) std::fprintf(stderr, "experiment: %s\n", line.c_str());
}

std::string run_name(const char* side, int seed) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-seed-%02d", side, seed);
  return name;
}

// One evolution run in `dir`: started, continued from its checkpoint, or
// left alone when finished.
void evolve_run(const Context& c, const std::string& experiment_file, std::uint64_t seed,
                const fs::path& dir) {
  say(c.o, "run " + dir.filename().string());
  const ExperimentSpec e = load_experiment(experiment_file);
  const MicroProblemSpec spec = make_problem_spec(c.sim, e, seed, c.threads);
  MicroProblem problem(spec);
  RunSettings s;
  s.dir = dir.string();
  s.generations = e.generations;
  s.resume = fs::exists(dir / "checkpoint.json");
  s.run_yaml = run_yaml_text(effective_config_yaml(c.sim, e, spec), seed, e.generations,
                             experiment_file, c.sim.dir);
  s.ga = {e.population, e.crossover_probability, e.mutation_probability};
  s.seed = seed;
  s.progress = !c.o.quiet;
  if (!s.resume) fs::create_directories(dir / "population");
  if (run_evolution(problem, s) == RunResult::kInterrupted)
    throw InputError(dir.string() + ": interrupted; run the same command again to continue");
}

// The vulture runs of P0 and P_last, seeds 1..N of `experiment_file`.
std::vector<fs::path> vulture_runs(const Context& c, const std::string& experiment_file) {
  std::vector<fs::path> runs;
  for (int seed = 1; seed <= c.scale.seeds; ++seed) {
    runs.push_back(c.out / "runs" / run_name("vultures", seed));
    evolve_run(c, experiment_file, seed, runs.back());
  }
  return runs;
}

std::vector<Individual> rank0(const fs::path& run, int generation) {
  std::vector<Individual> out;
  for (auto& ind : read_population_csv((run / generation_file_name(generation)).string(),
                                       {"damage_done", "survival"}))
    if (ind.rank == 0) out.push_back(std::move(ind));
  return out;
}

std::vector<Individual> final_front(const fs::path& run) {
  return read_population_csv((run / "front.csv").string(), {"damage_done", "survival"});
}

void write_points_csv(const fs::path& path, const std::vector<Individual>& set) {
  write_file_atomically(path.string(), population_csv(set, {"damage_done", "survival"}));
}

struct Unions {
  std::vector<Individual> u0, ulast, p0, plast;
  std::vector<int> ulast_seed;  // the run of each member of ulast
};

// The unions of the runs' first and last generations' fronts, and their
// non-dominated sets, into DIR/fronts.
Unions write_unions(const Context& c, const std::vector<fs::path>& runs, int last) {
  Unions u;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (auto& i : rank0(runs[k], 0)) u.u0.push_back(i);
    for (auto& i : rank0(runs[k], last)) {
      u.ulast.push_back(i);
      u.ulast_seed.push_back(static_cast<int>(k) + 1);
    }
  }
  u.p0 = nondominated_set(u.u0);
  u.plast = nondominated_set(u.ulast);
  write_points_csv(c.out / "fronts" / "U0.csv", u.u0);
  write_points_csv(c.out / "fronts" / "Ulast.csv", u.ulast);
  write_points_csv(c.out / "fronts" / "P0.csv", u.p0);
  write_points_csv(c.out / "fronts" / "Plast.csv", u.plast);
  return u;
}

// DIR/experiments/FILE: `evolving` evolving against the chromosome of
// `opponent`, with the scenarios, placements, tick limit and GA settings of
// `base`. Written once: a resumed stage finds the file its runs were made
// with (and `evolve --resume` would refuse a different one).
std::string write_stage_experiment(const Context& c, const ExperimentSpec& base,
                                   const std::string& file, const std::string& name,
                                   const std::string& description, const char* evolving,
                                   const Individual& opponent) {
  std::string bits, scenarios;
  for (auto bit : opponent.genome) bits += bit ? '1' : '0';
  for (const auto& s : base.scenarios) scenarios += (scenarios.empty() ? "" : ", ") + s;
  const std::string yaml =
      "experiment:\n  name: " + name + "\n  description: " + description +
      "\n  evolving_side: " + evolving + "\n  scenarios: [" + scenarios + "]\n" +
      "  fixed_controller: {chromosome: \"" + bits + "\"}\n" +
      "  placements: " + placements_name(base.placements) + "\n" +
      (base.placements == Placements::kShared
           ? "  placement_seed: " + std::to_string(base.placement_seed) + "\n"
           : std::string()) +
      (base.tick_limit > 0 ? "  tick_limit: " + std::to_string(base.tick_limit) + "\n"
                           : std::string()) +
      "ga:\n  population: " + std::to_string(base.population) +
      "\n  generations: " + std::to_string(base.generations) +
      "\n  crossover_probability: " + exact_decimal(base.crossover_probability) +
      "\n  mutation_probability: " + exact_decimal(base.mutation_probability) + "\n";
  const fs::path path = c.out / "experiments" / file;
  if (!fs::exists(path)) write_file_atomically(path.string(), yaml);
  return path.string();
}

// The seed of the run P_last's member `m` came from: nondominated_set keeps
// the first member of U_last with each objective vector.
int seed_of(const Unions& u, const Individual& m) {
  for (std::size_t k = 0; k < u.ulast.size(); ++k)
    if (u.ulast[k].objectives == m.objectives) return u.ulast_seed[k];
  return 0;
}

// "member 57 of runs/zealots-seed-01/front.csv (its damage done 0.512,
// survival 0.833)": a chosen opponent, as the experiment files and the
// report name it (no ': ', which would end a YAML scalar).
std::string member_text(const Individual& m, const std::string& front) {
  char objectives[96];
  std::snprintf(objectives, sizeof objectives, "its damage done %.3f, survival %.3f",
                m.objectives[0], m.objectives[1]);
  return "member " + std::to_string(m.id) + " of " + front + " (" + objectives + ")";
}

// The runs a chain made and what the report says of them.
struct ChainRuns {
  std::vector<fs::path> runs;   // the vulture runs of P0 and P_last
  std::string runs_experiment;  // their experiment file
  fs::path first;               // the run of the vultures' front-evolution figure
  fs::path zealots;             // the zealot run
  Unions unions;
  std::vector<PaperStage> stages;
  std::string statistics_opponent;  // the vulture runs' opponent
};

std::string runs_text(int seeds) {
  return seeds == 1 ? "runs/vultures-seed-01"
                    : "runs/vultures-seed-01 .. runs/" + run_name("vultures", seeds);
}

// The ten runs against the baseline zealots; the zealots against the vulture
// of P_last with the most damage done.
ChainRuns baseline_chain(const Context& c, const ExperimentSpec& vultures) {
  ChainRuns r;
  r.runs = vulture_runs(c, c.scale.experiment_file);
  r.runs_experiment = c.scale.experiment_file;
  r.first = r.runs.front();
  r.unions = write_unions(c, r.runs, vultures.generations - 1);
  const Individual& best = r.unions.plast.back();  // sorted by damage done
  const std::string zealots = write_stage_experiment(
      c, vultures, "zealots.yaml", "paper-zealots",
      "FZealots evolving against the evolved FVulture of the vultures' final front with the "
      "most damage done",
      "opponent", best);
  r.zealots = c.out / "runs" / run_name("zealots", 1);
  evolve_run(c, zealots, 1, r.zealots);
  const std::string best_front =
      "runs/" + run_name("vultures", seed_of(r.unions, best)) + "/front.csv";
  r.statistics_opponent = "the baseline FZealots";
  r.stages = {{"FVultures, seeds 1.." + std::to_string(c.scale.seeds), runs_text(c.scale.seeds),
               c.scale.experiment_file, r.statistics_opponent},
              {"FZealots, seed 1", "runs/zealots-seed-01", "experiments/zealots.yaml",
               "the FVulture of fronts/Plast.csv with the most damage done, " +
                   member_text(best, best_front)}};
  return r;
}

// The paper's "manual co-evolution": one vulture run against the baseline
// zealots (its first experiment), zealots against that run's bottom right,
// then the ten runs against the bottom right of the zealot run (the zealot
// doing the most damage).
ChainRuns paper_chain(const Context& c, const ExperimentSpec& vultures) {
  ChainRuns r;
  r.first = c.out / "runs" / run_name("vultures-baseline", 1);
  evolve_run(c, c.scale.experiment_file, 1, r.first);
  const std::string first_front = "runs/" + r.first.filename().string() + "/front.csv";
  const std::vector<Individual> first = final_front(r.first);
  const Individual& vulture = front_member(first, first_front, "most-damage-done");
  const std::string vulture_text = member_text(vulture, first_front);
  const std::string zealots = write_stage_experiment(
      c, vultures, "zealots.yaml", "paper-zealots",
      "FZealots evolving against the FVulture with the most damage done, " + vulture_text,
      "opponent", vulture);
  r.zealots = c.out / "runs" / run_name("zealots", 1);
  evolve_run(c, zealots, 1, r.zealots);

  const std::string zealot_front = "runs/zealots-seed-01/front.csv";
  const std::vector<Individual> zealot_run = final_front(r.zealots);
  const Individual& zealot = front_member(zealot_run, zealot_front, "most-damage-done");
  const std::string zealot_text = member_text(zealot, zealot_front);
  r.runs_experiment = write_stage_experiment(
      c, vultures, "vultures.yaml", "paper-vultures-vs-fzealot",
      "FVultures evolving against the FZealot with the most damage done, " + zealot_text, "player",
      zealot);
  r.runs = vulture_runs(c, r.runs_experiment);
  r.unions = write_unions(c, r.runs, vultures.generations - 1);
  r.statistics_opponent = "the FZealot with the most damage done, " + zealot_text;
  r.stages = {{"FVultures (the first experiment), seed 1", "runs/vultures-baseline-seed-01",
               c.scale.experiment_file, "the baseline FZealots"},
              {"FZealots, seed 1", "runs/zealots-seed-01", "experiments/zealots.yaml",
               "the FVulture with the most damage done, " + vulture_text},
              {"FVultures, seeds 1.." + std::to_string(c.scale.seeds), runs_text(c.scale.seeds),
               "experiments/vultures.yaml", r.statistics_opponent}};
  return r;
}

// DIR/chain.json names the chain the directory was started with: its runs
// and generated experiment files belong to that chain, and another chain
// continuing them would mix two experiments. A directory from before the
// file existed ran the baseline chain, the only one there was.
void settle_chain(const fs::path& out, OpponentChain chain) {
  const fs::path file = out / "chain.json";
  std::string recorded;
  std::error_code ec;
  if (fs::exists(file)) {
    try {
      recorded = nlohmann::json::parse(read_file(file.string())).at("chain").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file.string() + ": " + e.what());
    }
    parse_chain(recorded, file.string() + ": chain");
  } else if (fs::is_directory(out / "runs", ec) && !fs::is_empty(out / "runs", ec)) {
    recorded = chain_name(OpponentChain::kBaseline);
  }
  if (!recorded.empty() && recorded != chain_name(chain))
    throw InputError(out.string() + ": was started with the " + recorded + " chain, not " +
                     chain_name(chain) + "; continue it with --chain " + recorded +
                     ", or choose another --out");
  fs::create_directories(out);
  write_file_if_changed(file.string(), nlohmann::json{{"chain", chain_name(chain)}}.dump() + "\n");
}

// Each genome scored (their means over the scenarios), then mean and
// standard deviation over the genomes: what `micro3d evaluate` prints.
report::ObjectiveStats evaluate_stats(const Context& c, const ExperimentSpec& e,
                                      int random_scenarios, const std::vector<Genome>& genomes) {
  MicroProblem problem(
      evaluation_problem_spec(c.sim, e, random_scenarios, c.settings.statistics_seed, c.threads));
  std::vector<double> out(2 * genomes.size());
  problem.evaluate(genomes, 0, out);
  return report::summarise_objectives(out);
}

// 5. and 6.: random chromosomes on the training and on random scenarios; P0
// and P_last on the random scenarios; all against the ten runs' opponent.
void write_statistics(const Context& c, const ExperimentSpec& e, const Unions& u,
                      const fs::path& file) {
  if (fs::exists(file)) return;
  say(c.o, "evaluating random chromosomes, P0 and P_last");
  const std::vector<Genome> random =
      random_genomes(c.scale.random_chromosomes, c.settings.statistics_seed);
  auto genomes = [](const std::vector<Individual>& set) {
    std::vector<Genome> g;
    for (const auto& i : set) g.push_back(i.genome);
    return g;
  };
  const int n = c.scale.random_scenarios;
  const nlohmann::json json = {
      {"random_training", report::objective_stats_json(evaluate_stats(c, e, 0, random))},
      {"random_random", report::objective_stats_json(evaluate_stats(c, e, n, random))},
      {"R0", report::objective_stats_json(evaluate_stats(c, e, n, genomes(u.p0)))},
      {"Rlast", report::objective_stats_json(evaluate_stats(c, e, n, genomes(u.plast)))}};
  write_file_atomically(file.string(), json.dump(2) + "\n");
}

void write_both(const report::Figure& f, const fs::path& base) {
  report::write_figure(f, base.string() + ".svg", report::FigureFormat::kSvg);
  report::write_figure(f, base.string() + ".png", report::FigureFormat::kPng);
}

// Figures, drawn from the files just written (as `micro3d plot` would).
void write_figures(const Context& c, const ChainRuns& r) {
  const fs::path fig = c.out / "figures";
  write_both(report::front_evolution_figure(r.first.string(), c.scale.plot_every,
                                            "FVultures evolving against FZealots (seed 1)"),
             fig / "vultures-front-evolution");
  write_both(report::front_evolution_figure(r.zealots.string(), c.scale.plot_every,
                                            "FZealots evolving against an evolved FVulture"),
             fig / "zealots-front-evolution");
  for (const auto& [figure, name] : report::kExperimentFigureNames)
    write_both(report::experiment_figure(figure, c.out.string()), fig / name);
}

// Seconds over every finished invocation, this one included
// (DIR/stats/time.json; a killed invocation's time is lost).
double total_seconds(const fs::path& out, double seconds) {
  const fs::path file = out / "stats" / "time.json";
  double before = 0;
  if (fs::exists(file)) {
    try {
      before = nlohmann::json::parse(read_file(file.string())).at("seconds").get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file.string() + ": " + e.what());
    }
  }
  write_file_atomically(file.string(), nlohmann::json{{"seconds", before + seconds}}.dump() + "\n");
  return before + seconds;
}

void write_report(const Context& c, const ChainRuns& r, const ExperimentSpec& runs_e,
                  double seconds) {
  PaperReport report;
  report.scale = c.scale.name;
  report.chain = chain_name(c.chain);
  report.stages = r.stages;
  report.statistics_opponent = r.statistics_opponent;
  report.plot_every = c.scale.plot_every;
  report.out = c.o.out;
  report.config_dir = c.sim.dir;
  report.experiment_file = r.runs_experiment;
  report.seeds = c.scale.seeds;
  report.generations = runs_e.generations;
  report.population = runs_e.population;
  report.statistics_seed = c.settings.statistics_seed;
  report.random_scenarios = c.scale.random_scenarios;
  report.seconds = seconds;
  report.total_seconds = total_seconds(c.out, seconds);
  for (int k = 0; k < 2; ++k) {
    report.top[k] = r.unions.plast.front().objectives[k];
    report.bottom_right[k] = r.unions.plast.back().objectives[k];
  }
  const std::string stats = (c.out / "stats" / "evaluations.json").string();
  report.random_training = report::read_objective_stats(stats, "random_training");
  report.random_random = report::read_objective_stats(stats, "random_random");
  report.r0 = report::read_objective_stats(stats, "R0");
  report.rlast = report::read_objective_stats(stats, "Rlast");
  for (const GroupSpec& g : find_scenario(c.sim, "random").groups)
    (g.side == kPlayer ? report.random_scenario_vultures : report.random_scenario_zealots) +=
        g.count;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(c.out / "videos", ec))
    if (f.path().extension() == ".mp4") report.videos.push_back(f.path().filename().string());
  std::sort(report.videos.begin(), report.videos.end());
  write_file_atomically((c.out / "report.md").string(), paper_report_markdown(report));
  say(c.o, "report: " + (c.out / "report.md").string());
}

}  // namespace

void run_paper_experiment(const PaperExperimentOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const SimConfig sim = load_sim_config(resolve_config_dir(o.config_dir));
  const PaperSettings settings = load_paper_settings(sim.dir + "/experiments/paper.yaml");
  const PaperScale& scale = find_paper_scale(settings, o.scale);
  const OpponentChain chain = o.chain.empty() ? scale.chain : parse_chain(o.chain, "--chain");
  const ExperimentSpec vultures = load_experiment(scale.experiment_file);
  const Context c{o,
                  sim,
                  settings,
                  scale,
                  chain,
                  fs::path(o.out),
                  o.threads > 0 ? o.threads : default_thread_count()};
  settle_chain(c.out, chain);
  for (const char* sub : {"runs", "fronts", "stats", "figures", "experiments"})
    fs::create_directories(c.out / sub);
  say(o, std::string("chain ") + chain_name(chain));

  // 1. to 4.: the runs, the unions and non-dominated sets of the ten runs.
  const ChainRuns runs =
      chain == OpponentChain::kPaper ? paper_chain(c, vultures) : baseline_chain(c, vultures);
  const ExperimentSpec runs_e = load_experiment(runs.runs_experiment);
  write_statistics(c, runs_e, runs.unions, c.out / "stats" / "evaluations.json");
  write_figures(c, runs);
  // 7. Replays of P_last's and the zealot run's members, and their videos.
  record_paper_videos(o, sim);
  write_report(c, runs, runs_e,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace micro3d
