#include "app/nsga2_bench_command.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "base/input_error.hpp"
#include "nsga2/nsga2.hpp"
#include "nsga2/pareto.hpp"
#include "nsga2/zdt.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {
namespace {

enum class Coding { kBinary, kReal };
// Binary only: one two-point crossover of the whole string, or one inside
// each variable's substring.
enum class BinaryCrossover { kString, kVariable };

const std::map<std::string, Coding> kCodings = {{"binary", Coding::kBinary},
                                                {"real", Coding::kReal}};
const std::map<std::string, BinaryCrossover> kCrossovers = {
    {"string", BinaryCrossover::kString}, {"variable", BinaryCrossover::kVariable}};

struct BenchOptions {
  std::string problem, out;
  std::string coding_name = "binary", crossover_name = "string";  // keys of kCodings, kCrossovers
  Coding coding = Coding::kBinary;
  BinaryCrossover crossover = BinaryCrossover::kString;
  int population = 100, generations = 250;
  std::uint64_t seed = 1;
  double pc = 0.9, pm = -1, eta_c = 20, eta_m = 20;
};

// Runs the engine on `problem` and reports the final first front: the CSV
// of its minimised objectives, its hypervolume and its convergence.
template <class Engine, class ZdtLike>
void run_and_report(ZdtLike& problem, const typename Engine::Settings& settings,
                    const BenchOptions& opt) {
  Engine ga(problem, settings, opt.seed);
  ga.initialize();
  while (ga.generation() + 1 < opt.generations) ga.advance();
  std::string csv = "f1,f2\n";
  std::vector<double> front, minimised;
  for (const auto& ind : ga.first_front()) {
    const auto f = problem.minimised(ind.genome);
    char row[80];
    std::snprintf(row, sizeof row, "%.17g,%.17g\n", f[0], f[1]);
    csv += row;
    front.insert(front.end(), ind.objectives.begin(), ind.objectives.end());
    minimised.insert(minimised.end(), f.begin(), f.end());
  }
  write_file_atomically(opt.out, csv);
  const std::vector<double> true_front = zdt_pareto_front(parse_zdt(opt.problem));
  const auto r = problem.reference_point();
  const double ref[2] = {r[0], r[1]};
  std::printf(
      "%s (%s): population %d, %d generations, seed %llu: front of %zu points, hypervolume %.4f "
      "(optimum %.4f, reference point (%g, %g)), convergence %.6f (mean distance to the nearest "
      "of %zu samples of the true front)\n",
      opt.problem.c_str(), opt.coding_name.c_str(), opt.population, opt.generations,
      static_cast<unsigned long long>(opt.seed), front.size() / 2, hypervolume_2d(front, ref),
      problem.optimal_hypervolume(), -r[0], -r[1], convergence_metric(minimised, true_front, 2),
      true_front.size() / 2);
}

void run_bench(const BenchOptions& opt) {
  require_writable_location(opt.out);
  const Zdt which = parse_zdt(opt.problem);
  if (opt.coding == Coding::kReal) {
    if (opt.crossover != BinaryCrossover::kString)
      throw InputError("--crossover applies to --coding binary only");
    RealZdtProblem problem(which);
    run_and_report<RealNsga2>(problem, {opt.population, opt.pc, opt.eta_c, opt.pm, opt.eta_m}, opt);
    return;
  }
  ZdtProblem problem(which);
  Nsga2Settings settings{opt.population, opt.pc,
                         opt.pm >= 0 ? opt.pm : 1.0 / problem.genome_bits()};
  if (opt.crossover == BinaryCrossover::kVariable) settings.variable_bits = problem.variable_bits();
  run_and_report<Nsga2>(problem, settings, opt);
}

}  // namespace

void register_nsga2_bench_command(CLI::App& parent) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "nsga2-bench",
      "NSGA-II on a ZDT problem, binary- or real-coded; writes the final first front (f1, f2)");
  cmd->add_option("--problem", opt->problem, "zdt1, zdt2, zdt3 or zdt5 (zdt5: binary only)")
      ->required()
      ->check(CLI::IsMember({"zdt1", "zdt2", "zdt3", "zdt5"}));
  cmd->add_option("--coding", opt->coding_name,
                  "binary (30 bits a variable; two-point crossover, bit-flip mutation) or real "
                  "(30 variables in [0, 1]; SBX, polynomial mutation); default binary")
      ->check(CLI::IsMember(kCodings));
  cmd->add_option("--crossover", opt->crossover_name,
                  "Binary only: string (one two-point crossover of the whole genome, the "
                  "paper's; the default) or variable (one inside each variable's bits, each "
                  "with probability --pc, as Deb et al.'s NSGA-II code)")
      ->check(CLI::IsMember(kCrossovers));
  cmd->add_option("--pop", opt->population, "Population size")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000000));
  cmd->add_option("--gens", opt->generations, "Generations, generation 0 included")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", opt->seed, "Seed")->capture_default_str()->check(seed_validator());
  cmd->add_option("--pc", opt->pc,
                  "Crossover probability (per pair; per variable with "
                  "--crossover variable)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--pm", opt->pm,
                  "Mutation probability per bit (binary) or per variable (real); default: 1 / "
                  "genome length")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--eta-c", opt->eta_c, "SBX distribution index (real)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--eta-m", opt->eta_m, "Polynomial mutation distribution index (real)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--out", opt->out, "CSV file of the final front")->required();
  cmd->callback([opt] {
    opt->coding = kCodings.at(opt->coding_name);
    opt->crossover = kCrossovers.at(opt->crossover_name);
    run_bench(*opt);
  });
}

}  // namespace micro3d
