// NSGA-II as a whole: the ZDT validation against the literature, any
// population size, determinism, snapshot/restore and the evaluation cache.
#include <gtest/gtest.h>

#include <map>

#include "nsga2/nsga2.hpp"
#include "nsga2/pareto.hpp"
#include "nsga2/zdt.hpp"

namespace micro3d {
namespace {

double front_hypervolume(const Nsga2& ga, const Problem& p) {
  std::vector<double> f;
  for (const auto& ind : ga.first_front())
    f.insert(f.end(), ind.objectives.begin(), ind.objectives.end());
  const auto r = p.reference_point();
  const double ref[2] = {r[0], r[1]};
  return hypervolume_2d(f, ref);
}

double run_zdt(Zdt which, std::uint64_t seed, int population, int generations) {
  ZdtProblem p(which);
  Nsga2 ga(p, {population, 0.9, 1.0 / p.genome_bits()}, seed);
  ga.initialize();
  while (ga.generation() + 1 < generations) ga.advance();
  return front_hypervolume(ga, p);
}

// Deb et al. 2002's setting: population 100, 250 generations, p_c 0.9,
// p_m 1/L. Thresholds sit under the worst of seeds 1..20 of this
// implementation (`micro3d nsga2-bench`: ZDT1 0.6505, ZDT2 0.3142, ZDT3
// 0.9680 (a run that misses one of ZDT3's five segments), ZDT5 281.5, of
// optima 0.6667, 0.3333, 1.0444, 300.73) and far above what random search
// with the same budget reaches (0, 0, 0, 231), or a disruptive p_m of 0.05
// per bit (seed 11: 0.38, 0.03, 0.72; on the deceptive ZDT5 it does no
// harm: 284).
struct ZdtCase {
  Zdt which;
  double threshold;
  double optimum;
};

class ZdtValidation : public ::testing::TestWithParam<ZdtCase> {};

TEST_P(ZdtValidation, ReachesNearTheAnalyticOptimum) {
  const ZdtCase c = GetParam();
  ZdtProblem p(c.which);
  EXPECT_NEAR(p.optimal_hypervolume(), c.optimum, 1e-3);
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const double hv = run_zdt(c.which, seed, 100, 250);
    EXPECT_GE(hv, c.threshold) << "seed " << seed;
    EXPECT_LE(hv, c.optimum + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Deb2002, ZdtValidation,
    ::testing::Values(ZdtCase{Zdt::k1, 0.64, 0.6667}, ZdtCase{Zdt::k2, 0.30, 0.3333},
                      ZdtCase{Zdt::k3, 0.95, 1.0444}, ZdtCase{Zdt::k5, 280, 300.7275}),
    [](const auto& info) {
      return "zdt" + std::to_string(static_cast<int>(info.index) + (info.index == 3 ? 2 : 1));
    });

TEST(ZdtValidation, RandomSearchWithTheSameBudgetMissesTheThresholds) {
  for (auto [which, threshold] : {std::pair{Zdt::k1, 0.64}, std::pair{Zdt::k5, 280.0}}) {
    ZdtProblem p(which);
    Rng rng(1);
    std::vector<Genome> genomes(25000, Genome(p.genome_bits()));
    for (auto& g : genomes)
      for (auto& b : g) b = static_cast<std::uint8_t>(rng.next() >> 63);
    std::vector<double> f(genomes.size() * 2);
    p.evaluate(genomes, 0, f);
    const auto r = p.reference_point();
    const double ref[2] = {r[0], r[1]};
    EXPECT_LT(hypervolume_2d(f, ref), threshold);
  }
}

TEST(Nsga2, AnyPopulationSizeWorks) {
  ZdtProblem p(Zdt::k1);
  for (int n : {2, 3, 7, 50, 51}) {
    Nsga2 ga(p, {n, 0.9, 0.01}, 5);
    ga.initialize();
    for (int g = 0; g < 5; ++g) ga.advance();
    EXPECT_EQ(static_cast<int>(ga.population().size()), n);
    EXPECT_EQ(ga.evaluations(), static_cast<std::uint64_t>(6 * n));
    EXPECT_FALSE(ga.first_front().empty());
  }
  EXPECT_THROW(Nsga2(p, {1, 0.9, 0.01}, 1), std::invalid_argument);
}

TEST(Nsga2, ElitismNeverLosesTheFrontsHypervolumeWhileTheFrontFits) {
  ZdtProblem p(Zdt::k2);
  Nsga2 ga(p, {60, 0.9, 1.0 / 900}, 21);
  ga.initialize();
  double previous = front_hypervolume(ga, p);
  for (int g = 0; g < 40; ++g) {
    ga.advance();
    const double now = front_hypervolume(ga, p);
    if (static_cast<int>(ga.first_front().size()) < 60) {
      EXPECT_GE(now, previous - 1e-12) << g;
    }
    previous = now;
  }
}

TEST(Nsga2, SameSeedSameRunOtherSeedOtherRun) {
  ZdtProblem p(Zdt::k3);
  auto run = [&](std::uint64_t seed) {
    Nsga2 ga(p, {20, 0.9, 0.01}, seed);
    ga.initialize();
    for (int g = 0; g < 10; ++g) ga.advance();
    return ga.population();
  };
  const auto a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].genome, b[i].genome);
    EXPECT_EQ(a[i].objectives, b[i].objectives);
    EXPECT_EQ(a[i].id, b[i].id);
  }
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || a[i].genome != c[i].genome;
  EXPECT_TRUE(differs);
}

TEST(Nsga2, RestoringASnapshotContinuesExactly) {
  ZdtProblem p(Zdt::k1);
  Nsga2 straight(p, {30, 0.9, 0.01}, 9);
  straight.initialize();
  for (int g = 0; g < 12; ++g) straight.advance();

  Nsga2 first(p, {30, 0.9, 0.01}, 9);
  first.initialize();
  for (int g = 0; g < 5; ++g) first.advance();
  Nsga2 resumed(p, {30, 0.9, 0.01}, first.snapshot());
  for (int g = 0; g < 7; ++g) resumed.advance();
  ASSERT_EQ(resumed.generation(), straight.generation());
  EXPECT_EQ(resumed.evaluations(), straight.evaluations());
  for (std::size_t i = 0; i < straight.population().size(); ++i) {
    EXPECT_EQ(resumed.population()[i].genome, straight.population()[i].genome);
    EXPECT_EQ(resumed.population()[i].rank, straight.population()[i].rank);
    EXPECT_EQ(resumed.population()[i].crowding, straight.population()[i].crowding);
  }
}

// Counts what reaches the problem.
class CountingProblem : public Problem {
 public:
  int genome_bits() const override { return 4; }
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"a", "b"}; }
  std::vector<double> reference_point() const override { return {-1, -1}; }
  void evaluate(std::span<const Genome> genomes, int, std::span<double> out) override {
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      ++seen[std::string(genomes[i].begin(), genomes[i].end())];
      out[2 * i] = genomes[i][0] + genomes[i][1];
      out[2 * i + 1] = genomes[i][2] + genomes[i][3];
    }
  }
  std::uint64_t evaluation_epoch(int generation) const override { return redraw ? generation : 0; }
  std::map<std::string, int> seen;
  bool redraw = false;
};

TEST(EvaluationCache, EachGenomeIsEvaluatedOncePerEpoch) {
  CountingProblem p;
  EvaluationCache cache;
  const std::vector<Genome> batch = {{1, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 1, 0}};
  std::vector<double> out;
  cache.evaluate(p, batch, 0, out);
  cache.evaluate(p, batch, 1, out);
  EXPECT_EQ(p.seen.size(), 2u);
  for (const auto& [key, count] : p.seen) EXPECT_EQ(count, 1) << "evaluated again";
  EXPECT_EQ(cache.misses(), 2u);
  EXPECT_EQ(cache.hits(), 4u);
  EXPECT_EQ(out, (std::vector<double>{1, 1, 1, 1, 1, 1}));
  p.redraw = true;  // a new epoch: the cached values no longer hold
  cache.evaluate(p, batch, 2, out);
  for (const auto& [key, count] : p.seen) EXPECT_EQ(count, 2);
}

TEST(EvaluationCache, ARunNeverSimulatesAGenomeTwice) {
  CountingProblem p;  // 4 bits: only 16 genomes exist, so repeats are certain
  Nsga2 ga(p, {10, 0.9, 0.2}, 1);
  ga.initialize();
  for (int g = 0; g < 20; ++g) ga.advance();
  for (const auto& [key, count] : p.seen) EXPECT_EQ(count, 1);
  EXPECT_EQ(ga.evaluations(), 210u);
  EXPECT_GT(ga.cache().hits(), 150u);
}

}  // namespace
}  // namespace micro3d
