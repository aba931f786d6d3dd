// The engine beside pagmo2's nsga2 on ZDT1-3 at Deb et al. 2002's budget
// (population 100, 25 000 evaluations): ours binary-coded (one two-point
// crossover of the string, the paper's, and one inside each variable, as
// Deb's code), ours real-coded and pagmo2 real-coded over seeds 1..N, every
// front scored by the same code (hypervolume_2d against (1, 1),
// convergence_metric against zdt_pareto_front), as a Markdown table of means
// and standard deviations, with each run's wall time. pagmo2 runs as a
// separate program, ../shared/bench/pagmo-zdt.cpp built outside the
// repository (its header says how); without one, only our codings are run.
//
// Generations: ours count generation 0 (the random population), pagmo2's
// count evolve steps after it, so ours --gens G equals pagmo2's G - 1.
//
// Run: build/benchmarks/zdt_comparison [PAGMO_ZDT_PROGRAM] [SEEDS]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "nsga2/nsga2.hpp"
#include "nsga2/pareto.hpp"
#include "nsga2/zdt.hpp"

namespace {

using namespace micro3d;

constexpr int kPopulation = 100, kGenerations = 250;

struct Score {
  double hypervolume = 0, convergence = 0, convergence_500 = 0, seconds = 0;
};

// Deb et al. 2002's reference set, as we read "500 uniformly spaced
// solutions": f1 = k / 499 on the curve g = 1, the dominated ones (ZDT3)
// dropped. Its spacing alone puts a front lying on the true front at a mean
// distance of about 0.0007 (ZDT1), so it reads higher than the dense sample.
std::vector<double> deb_sample(Zdt which) {
  const RealZdtProblem curve(which, 2);  // x = (f1, 0): g = 1
  std::vector<double> sample;
  double lowest = INFINITY;
  for (int k = 0; k < 500; ++k) {
    const auto f = curve.minimised(std::vector<double>{k / 499.0, 0.0});
    if (f[1] >= lowest) continue;
    lowest = f[1];
    sample.insert(sample.end(), f.begin(), f.end());
  }
  return sample;
}

// Scores a front of minimised (f1, f2) rows.
Score score(Zdt which, const std::vector<double>& minimised, double seconds) {
  std::vector<double> negated(minimised.size());
  for (std::size_t i = 0; i < minimised.size(); ++i) negated[i] = -minimised[i];
  const double ref[2] = {-1.0, -1.0};
  return {hypervolume_2d(negated, ref), convergence_metric(minimised, zdt_pareto_front(which), 2),
          convergence_metric(minimised, deb_sample(which), 2), seconds};
}

template <class Engine, class ZdtLike>
Score run_ours(Zdt which, ZdtLike& problem, const typename Engine::Settings& settings,
               std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  Engine ga(problem, settings, seed);
  ga.initialize();
  while (ga.generation() + 1 < kGenerations) ga.advance();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<double> front;
  for (const auto& ind : ga.first_front()) {
    const auto f = problem.minimised(ind.genome);
    front.insert(front.end(), f.begin(), f.end());
  }
  return score(which, front, seconds);
}

// pagmo-zdt PROBLEM_ID POP GENS SEED prints "f1,f2" then one row a member;
// returns that front and the program's wall time.
std::vector<double> pagmo_front(const std::string& program, int id, int generations,
                                std::uint64_t seed, double& seconds) {
  const std::string command = program + " " + std::to_string(id) + " " +
                              std::to_string(kPopulation) + " " + std::to_string(generations) +
                              " " + std::to_string(seed);
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::vector<double> front;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) {
    double f1, f2;
    if (std::sscanf(line, "%lf,%lf", &f1, &f2) == 2) front.push_back(f1), front.push_back(f2);
  }
  if (::pclose(pipe) != 0 || front.empty()) throw std::runtime_error(command + " failed");
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return front;
}

// The seconds exclude the program's start-up (about 0.13 s here: loading
// pagmo2 and TBB), measured by the same run with no generations.
Score run_pagmo(const std::string& program, Zdt which, int id, std::uint64_t seed) {
  double startup = 0, seconds = 0;
  pagmo_front(program, id, 0, seed, startup);
  const std::vector<double> front = pagmo_front(program, id, kGenerations - 1, seed, seconds);
  return score(which, front, seconds - startup);
}

struct Summary {
  double mean = 0, sd = 0;
};

Summary summarise(const std::vector<Score>& scores, double Score::*field) {
  Summary s;
  for (const auto& x : scores) s.mean += x.*field;
  s.mean /= static_cast<double>(scores.size());
  for (const auto& x : scores) s.sd += (x.*field - s.mean) * (x.*field - s.mean);
  s.sd = scores.size() > 1 ? std::sqrt(s.sd / static_cast<double>(scores.size() - 1)) : 0;
  return s;
}

void print_row(const char* problem, const char* who, const std::vector<Score>& scores) {
  const Summary hv = summarise(scores, &Score::hypervolume);
  const Summary cv = summarise(scores, &Score::convergence);
  const Summary cv500 = summarise(scores, &Score::convergence_500);
  const Summary t = summarise(scores, &Score::seconds);
  std::printf("| %s | %s | %.4f ± %.4f | %.5f ± %.5f | %.5f ± %.5f | %.3f |\n", problem, who,
              hv.mean, hv.sd, cv.mean, cv.sd, cv500.mean, cv500.sd, t.mean);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string pagmo = argc > 1 ? argv[1] : "";
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 10;
  std::printf(
      "Population %d, %d generations (generation 0 included; pagmo2 gens %d), seeds 1..%d\n\n",
      kPopulation, kGenerations, kGenerations - 1, seeds);
  std::printf(
      "| problem | engine | hypervolume | convergence | convergence, 500 samples | seconds a run "
      "|\n|---|---|---|---|---|---|\n");
  for (const int id : {1, 2, 3}) {
    const Zdt which = parse_zdt("zdt" + std::to_string(id));
    std::vector<Score> binary, per_variable, real, peer;
    for (int seed = 1; seed <= seeds; ++seed) {
      ZdtProblem bp(which);
      Nsga2Settings settings{kPopulation, 0.9, 1.0 / bp.genome_bits()};
      binary.push_back(run_ours<Nsga2>(which, bp, settings, seed));
      settings.variable_bits = bp.variable_bits();
      per_variable.push_back(run_ours<Nsga2>(which, bp, settings, seed));
      RealZdtProblem rp(which);
      real.push_back(run_ours<RealNsga2>(which, rp, {.population = kPopulation}, seed));
      if (!pagmo.empty()) peer.push_back(run_pagmo(pagmo, which, id, seed));
    }
    const std::string name = "ZDT" + std::to_string(id);
    print_row(name.c_str(), "micro3d binary", binary);
    print_row(name.c_str(), "micro3d binary, per-variable crossover", per_variable);
    print_row(name.c_str(), "micro3d real", real);
    if (!peer.empty()) print_row(name.c_str(), "pagmo2 real", peer);
  }
}
