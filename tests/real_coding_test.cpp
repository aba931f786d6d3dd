// The real coding: SBX and polynomial mutation measured against their
// distributions, the coding's checks, the real-coded ZDT problems and the
// engine on them, and the convergence metric with its sample of the true
// Pareto front.
#include <gtest/gtest.h>

#include <cmath>

#include "nsga2/codings.hpp"
#include "nsga2/nsga2.hpp"
#include "nsga2/pareto.hpp"
#include "nsga2/variation.hpp"
#include "nsga2/zdt.hpp"

namespace micro3d {
namespace {

Bounds box(int n, double lo, double hi) {
  return {std::vector<double>(n, lo), std::vector<double>(n, hi)};
}

// Five standard errors of a proportion p estimated from `trials`.
double tolerance(double p, int trials) {
  return 5 * std::sqrt(p * (1 - p) / trials);
}

TEST(Sbx, ChildrenStayWithinTheBounds) {
  Rng rng(1);
  const Bounds b = box(8, -2, 3);
  for (double eta : {0.0, 1.0, 20.0}) {
    for (int t = 0; t < 20000; ++t) {
      RealVector x(8), y(8);
      for (int i = 0; i < 8; ++i) {
        // Some parents on the bounds, where the spread must shrink to nothing.
        x[i] = i == 0 ? -2 : rng.uniform(-2, 3);
        y[i] = i == 1 ? 3 : rng.uniform(-2, 3);
      }
      sbx_crossover(x, y, b, 1.0, eta, rng);
      for (int i = 0; i < 8; ++i) {
        ASSERT_GE(x[i], -2) << eta;
        ASSERT_LE(x[i], 3) << eta;
        ASSERT_GE(y[i], -2) << eta;
        ASSERT_LE(y[i], 3) << eta;
      }
    }
  }
}

TEST(Sbx, EqualRoomOnBothSidesKeepsTheParentsMean) {
  // Parents 0.3 and 0.7 in [0, 1]: both truncations are the same, so the
  // children are symmetric about 0.5.
  Rng rng(2);
  int crossed = 0;
  for (int t = 0; t < 10000; ++t) {
    RealVector x{0.3}, y{0.7};
    sbx_crossover(x, y, box(1, 0, 1), 1.0, 5, rng);
    EXPECT_NEAR(x[0] + y[0], 1.0, 1e-12);
    crossed += x[0] != 0.3 && x[0] != 0.7;
  }
  EXPECT_NEAR(crossed / 10000.0, 0.5, tolerance(0.5, 10000));
}

// |c2 - c1| / |y2 - y1| of parents 0 and 1 far from the bounds.
std::vector<double> spreads(double eta, int trials, Rng& rng) {
  std::vector<double> beta;
  const Bounds b = box(1, -1e9, 1e9);
  while (static_cast<int>(beta.size()) < trials) {
    RealVector x{0.0}, y{1.0};
    sbx_crossover(x, y, b, 1.0, eta, rng);
    if (x[0] != 0.0 || y[0] != 1.0) beta.push_back(std::abs(y[0] - x[0]));
  }
  return beta;
}

TEST(Sbx, SpreadFollowsItsDistribution) {
  // Untruncated, P(beta <= b) = b^(eta + 1) / 2 for b <= 1, and
  // E|beta - 1| = 1 / (2 (eta + 2)) + 1 / (2 eta).
  Rng rng(3);
  const int trials = 40000;
  for (double eta : {2.0, 20.0}) {
    const std::vector<double> beta = spreads(eta, trials, rng);
    int below1 = 0, below09 = 0;
    double deviation = 0;
    for (double x : beta) below1 += x <= 1, below09 += x <= 0.9, deviation += std::abs(x - 1);
    const double p09 = 0.5 * std::pow(0.9, eta + 1);
    EXPECT_NEAR(below1 / double(trials), 0.5, tolerance(0.5, trials)) << eta;
    EXPECT_NEAR(below09 / double(trials), p09, tolerance(p09, trials)) << eta;
    const double expected = 0.5 / (eta + 2) + 0.5 / eta;
    EXPECT_NEAR(deviation / trials, expected, 0.05 * expected) << eta;
  }
}

TEST(Sbx, LargerIndexKeepsChildrenNearerTheirParents) {
  Rng rng(4);
  double previous = INFINITY;
  for (double eta : {1.0, 5.0, 20.0, 100.0}) {
    double deviation = 0;
    for (double x : spreads(eta, 5000, rng)) deviation += std::abs(x - 1);
    EXPECT_LT(deviation / 5000, previous) << eta;
    previous = deviation / 5000;
  }
  EXPECT_LT(previous, 0.02);  // eta 100: children within a few percent of the parents
}

TEST(Sbx, CrossesAtItsRateAndLeavesEqualParentsAlone) {
  Rng rng(5);
  const int trials = 20000;
  int changed = 0;
  for (int t = 0; t < trials; ++t) {
    RealVector x(30, 0.25), y(30, 0.75);
    sbx_crossover(x, y, box(30, 0, 1), 0.9, 20, rng);
    changed += x != RealVector(30, 0.25);
  }
  // A crossed pair leaves every one of 30 variables alone with probability 2^-30.
  EXPECT_NEAR(changed / double(trials), 0.9, tolerance(0.9, trials));
  RealVector x(5, 0.4), y(5, 0.4);
  sbx_crossover(x, y, box(5, 0, 1), 1.0, 20, rng);
  EXPECT_EQ(x, RealVector(5, 0.4));
  EXPECT_EQ(y, RealVector(5, 0.4));
}

TEST(PolynomialMutation, StaysWithinTheBounds) {
  Rng rng(6);
  const Bounds b = box(3, -1, 1);
  for (double eta : {0.0, 20.0}) {
    for (int t = 0; t < 20000; ++t) {
      RealVector x{-1.0, 1.0, rng.uniform(-1, 1)};
      polynomial_mutation(x, b, 1.0, eta, rng);
      for (double v : x) {
        ASSERT_GE(v, -1);
        ASSERT_LE(v, 1);
      }
    }
  }
}

TEST(PolynomialMutation, RateAndSpreadFollowItsDistribution) {
  // From the middle of [0, 1] the truncation is negligible ((1/2)^21): a
  // variable moves with probability p, down or up alike, by a mean
  // |delta| of 1 / (eta + 2).
  Rng rng(7);
  const int trials = 200000;
  const double p = 0.3, eta = 20;
  int moved = 0, down = 0;
  double size = 0;
  for (int t = 0; t < trials; ++t) {
    RealVector x{0.5};
    polynomial_mutation(x, box(1, 0, 1), p, eta, rng);
    if (x[0] == 0.5) continue;
    ++moved;
    down += x[0] < 0.5;
    size += std::abs(x[0] - 0.5);
  }
  EXPECT_NEAR(moved / double(trials), p, tolerance(p, trials));
  EXPECT_NEAR(down / double(moved), 0.5, tolerance(0.5, moved));
  // 2.5% is about 6 standard errors: an index off by one (1 / (eta + 1)) fails.
  EXPECT_NEAR(size / moved, 1 / (eta + 2), 0.025 / (eta + 2));
}

TEST(RealOperators, SameSeedSameChildren) {
  auto children = [](std::uint64_t seed) {
    Rng rng(seed);
    RealVector x(10), y(10);
    for (int i = 0; i < 10; ++i) x[i] = rng.uniform(), y[i] = rng.uniform();
    sbx_crossover(x, y, box(10, 0, 1), 0.9, 20, rng);
    polynomial_mutation(x, box(10, 0, 1), 0.5, 20, rng);
    polynomial_mutation(y, box(10, 0, 1), 0.5, 20, rng);
    x.insert(x.end(), y.begin(), y.end());
    return x;
  };
  EXPECT_EQ(children(8), children(8));
  EXPECT_NE(children(8), children(9));
}

class BoxProblem : public RealProblem {
 public:
  explicit BoxProblem(Bounds b) : b_(std::move(b)) {}
  Bounds bounds() const override { return b_; }
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"a", "b"}; }
  std::vector<double> reference_point() const override { return {-1, -1}; }
  void evaluate(std::span<const RealVector>, int, std::span<double>) override {}

 private:
  Bounds b_;
};

TEST(RealCoding, RefusesABadBoxAndDefaultsMutationToOneOverN) {
  EXPECT_THROW(RealCoding(BoxProblem(box(0, 0, 1)), {}), std::invalid_argument);
  EXPECT_THROW(RealCoding(BoxProblem({{0, 1}, {1}}), {}), std::invalid_argument);
  EXPECT_THROW(RealCoding(BoxProblem(box(2, 1, 1)), {}), std::invalid_argument);
  EXPECT_THROW(RealCoding(BoxProblem(box(2, 0, INFINITY)), {}), std::invalid_argument);
  EXPECT_THROW(RealCoding(BoxProblem(box(2, 0, 1)), {.crossover_eta = -1}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(RealCoding(BoxProblem(box(40, 0, 1)), {}).mutation_probability(), 1.0 / 40);
  EXPECT_DOUBLE_EQ(
      RealCoding(BoxProblem(box(40, 0, 1)), {.mutation_probability = 0.3}).mutation_probability(),
      0.3);
}

TEST(RealCoding, RandomGenomesFillTheBox) {
  const RealCoding coding(BoxProblem({{-3, 10}, {-1, 20}}), {});
  Rng rng(10);
  double sum0 = 0, sum1 = 0;
  const int trials = 20000;
  for (int t = 0; t < trials; ++t) {
    const RealVector x = coding.random_genome(rng);
    ASSERT_EQ(x.size(), 2u);
    ASSERT_TRUE(x[0] >= -3 && x[0] < -1);
    ASSERT_TRUE(x[1] >= 10 && x[1] < 20);
    sum0 += x[0], sum1 += x[1];
  }
  EXPECT_NEAR(sum0 / trials, -2, 0.02);
  EXPECT_NEAR(sum1 / trials, 15, 0.1);
}

TEST(RealZdt, AgreesWithTheBinaryCodingOnDecodedGenomes) {
  Rng rng(11);
  for (Zdt which : {Zdt::k1, Zdt::k2, Zdt::k3}) {
    ZdtProblem binary(which);
    RealZdtProblem real(which);
    Genome g(900);
    for (auto& bit : g) bit = static_cast<std::uint8_t>(rng.next() >> 63);
    RealVector x(30);
    for (int i = 0; i < 30; ++i) {
      double v = 0;
      for (int k = 0; k < 30; ++k) v = 2 * v + g[30 * i + k];
      x[i] = v / (std::ldexp(1.0, 30) - 1);
    }
    EXPECT_EQ(binary.minimised(g), real.minimised(x));
  }
  EXPECT_THROW(RealZdtProblem(Zdt::k5), std::exception);
  const Bounds b = RealZdtProblem(Zdt::k1, 12).bounds();
  EXPECT_EQ(b.lower, std::vector<double>(12, 0.0));
  EXPECT_EQ(b.upper, std::vector<double>(12, 1.0));
}

// Front of a run of real-coded NSGA-II (pagmo2's defaults), minimised.
std::vector<double> real_run_front(Zdt which, std::uint64_t seed, const RealNsga2Settings& s) {
  RealZdtProblem p(which);
  RealNsga2 ga(p, s, seed);
  ga.initialize();
  while (ga.generation() + 1 < 250) ga.advance();
  std::vector<double> front;
  for (const auto& ind : ga.first_front()) {
    const auto f = p.minimised(ind.genome);
    front.insert(front.end(), f.begin(), f.end());
  }
  return front;
}

double zdt_hypervolume(const std::vector<double>& minimised) {
  std::vector<double> negated;
  for (double v : minimised) negated.push_back(-v);
  const double ref[2] = {-1, -1};
  return hypervolume_2d(negated, ref);
}

// Deb et al. 2002's budget. Over seeds 1..30 the worst ZDT1 run reached
// hypervolume 0.6590 (optimum 0.6667) and convergence 0.0013; on seeds
// 11..13 without crossover the runs reach 0.13 to 0.27, without mutation
// 0.35 to 0.44, with a flat SBX (eta_c 0) 0.650 to 0.653 and convergence
// above 0.006.
TEST(RealNsga2, Zdt1ReachesNearTheOptimum) {
  const std::vector<double> true_front = zdt_pareto_front(Zdt::k1);
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const std::vector<double> front = real_run_front(Zdt::k1, seed, {.population = 100});
    EXPECT_GE(zdt_hypervolume(front), 0.655) << seed;
    EXPECT_LT(convergence_metric(front, true_front, 2), 0.004) << seed;
  }
}

TEST(RealNsga2, SameSeedSameRun) {
  const RealNsga2Settings s{.population = 20};
  EXPECT_EQ(real_run_front(Zdt::k2, 3, s), real_run_front(Zdt::k2, 3, s));
  EXPECT_NE(real_run_front(Zdt::k2, 3, s), real_run_front(Zdt::k2, 4, s));
}

TEST(ParetoFrontSample, IsDenseOnTheCurveAndZdt3HasFivePieces) {
  for (Zdt which : {Zdt::k1, Zdt::k2, Zdt::k3}) {
    const std::vector<double> f = zdt_pareto_front(which);
    EXPECT_EQ(f[0], 0.0);
    int gaps = 0;
    for (std::size_t i = 2; i < f.size(); i += 2) {
      ASSERT_GT(f[i], f[i - 2]);
      ASSERT_LT(f[i + 1], f[i - 1]);  // non-dominated: f2 falls as f1 rises
      const double step = std::hypot(f[i] - f[i - 2], f[i + 1] - f[i - 1]);
      if (step > kParetoFrontSpacing) {
        ++gaps;
        EXPECT_GT(step, 0.05);  // only between ZDT3's pieces
      }
    }
    EXPECT_EQ(gaps, which == Zdt::k3 ? 4 : 0);
    EXPECT_NEAR(f[f.size() - 2], which == Zdt::k3 ? 0.8518 : 1.0, 1e-4);
  }
}

TEST(ConvergenceMetric, MeanDistanceToTheNearestSample) {
  const std::vector<double> zdt2 = zdt_pareto_front(Zdt::k2);
  // (0, 1.05) is nearest to the front's end (0, 1); (0.5, 0.75) lies on it.
  EXPECT_NEAR(convergence_metric(std::vector<double>{0, 1.05}, zdt2, 2), 0.05, 1e-12);
  EXPECT_LT(convergence_metric(std::vector<double>{0.5, 0.75}, zdt2, 2), kParetoFrontSpacing / 2);
  EXPECT_NEAR(convergence_metric(std::vector<double>{0, 1.05, 0.5, 0.75}, zdt2, 2), 0.025, 1e-4);
  EXPECT_EQ(convergence_metric(std::vector<double>{}, zdt2, 2), 0.0);
  // Three objectives: the nearest of two samples.
  EXPECT_DOUBLE_EQ(
      convergence_metric(std::vector<double>{1, 2, 2}, std::vector<double>{0, 0, 0, 1, 2, 4}, 3),
      2.0);
}

}  // namespace
}  // namespace micro3d
