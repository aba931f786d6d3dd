#include "app/nsga2_bench_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "evolve/nsga2.hpp"
#include "evolve/pareto.hpp"
#include "evolve/run_files.hpp"
#include "evolve/zdt.hpp"

namespace micro3d {
namespace {

struct BenchOptions {
  std::string problem, out;
  int population = 100, generations = 250;
  std::uint64_t seed = 1;
  double pc = 0.9, pm = -1;
};

void run_bench(const BenchOptions& opt) {
  require_writable_location(opt.out);
  ZdtProblem problem(parse_zdt(opt.problem));
  const double pm = opt.pm >= 0 ? opt.pm : 1.0 / problem.genome_bits();
  Nsga2 ga(problem, {opt.population, opt.pc, pm}, opt.seed);
  ga.initialize();
  while (ga.generation() + 1 < opt.generations) ga.advance();
  std::string csv = "f1,f2\n";
  std::vector<double> front;
  for (const auto& ind : ga.first_front()) {
    const auto f = problem.minimised(ind.genome);
    char row[80];
    std::snprintf(row, sizeof row, "%.17g,%.17g\n", f[0], f[1]);
    csv += row;
    front.insert(front.end(), ind.objectives.begin(), ind.objectives.end());
  }
  write_file_atomic(opt.out, csv);
  const auto r = problem.reference_point();
  const double ref[2] = {r[0], r[1]};
  std::printf(
      "%s: population %d, %d generations, seed %llu: front of %zu points, hypervolume %.4f "
      "(optimum %.4f, reference point (%g, %g))\n",
      opt.problem.c_str(), opt.population, opt.generations,
      static_cast<unsigned long long>(opt.seed), front.size() / 2, hypervolume_2d(front, ref),
      problem.optimal_hypervolume(), -r[0], -r[1]);
}

}  // namespace

void register_nsga2_bench_command(CLI::App& parent) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "nsga2-bench",
      "NSGA-II on a binary-coded ZDT problem; writes the final first front (f1, f2)");
  cmd->add_option("--problem", opt->problem, "zdt1, zdt2, zdt3 or zdt5")
      ->required()
      ->check(CLI::IsMember({"zdt1", "zdt2", "zdt3", "zdt5"}));
  cmd->add_option("--pop", opt->population, "Population size")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000000));
  cmd->add_option("--gens", opt->generations, "Generations, generation 0 included")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", opt->seed, "Seed")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pc", opt->pc, "Crossover probability")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--pm", opt->pm, "Mutation probability per bit (default: 1 / genome length)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--out", opt->out, "CSV file of the final front")->required();
  cmd->callback([opt] { run_bench(*opt); });
}

}  // namespace micro3d
