// The pair kernels against a plain reference loop, and the sign of every one
// of the 13 fields: attraction moves a unit toward the other, repulsion away.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "base/rng.hpp"
#include "sim/potential_fields.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using test::distance;
using test::place;

double reference_power(double x, double e) {
  return std::pow(x, e);
}

double reference_law(const PairLaw& law, double d) {
  const double x = 1.0 + d / 1000.0;
  return law.attract.c * reference_power(x, law.attract.e) -
         law.repel.c * reference_power(x, law.repel.e);
}

TEST(IntegerPower, MatchesPowOverTheExponentRange) {
  for (int e = kMinExponent; e <= kMaxExponent; ++e) {
    for (double x : {1.0, 1.001, 1.5, 2.0, 7.3, 15.1}) {
      EXPECT_NEAR(integer_power(x, 1.0 / x, e), std::pow(x, e), 1e-12 * std::pow(x, e))
          << "x " << x << " e " << e;
    }
  }
}

struct RefUnit {
  double x, y, z, h, w;
  double friend_t = 0, enemy_t = 0;
};

// Integer exponents (what chromosomes give) or, with `fractional`, any
// exponent in the range (parameter files such as FastEcslent's baseline).
ControllerParams random_controller(Rng& rng, bool fractional = false) {
  ControllerParams p;
  for (auto& f : p.fields) {
    f.c = rng.uniform(-1e4, 1e4);
    f.e = fractional ? rng.uniform(kMinExponent, kMaxExponent)
                     : static_cast<double>(static_cast<int>(rng.below(16)) - 7);
  }
  return p;
}

// Random blocks; the kernels must agree with the obvious double loop, and the
// per-unit terms computed in lanes must equal the scalar functions exactly.
TEST(PairKernels, AgreeWithAReferenceLoop) {
  Rng rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int na = 1 + static_cast<int>(rng.below(9));
    const int nb = 1 + static_cast<int>(rng.below(35));
    // Every fourth trial with fractional exponents (the std::pow path, which
    // skips the padding lanes of a row's last group), and every eighth from
    // the second with them on a's laws only (b's integer laws then run in
    // the kernels' padding-skipping instantiation).
    const bool fractional_b = trial % 4 == 3, fractional_a = fractional_b || trial % 8 == 1;
    const ControllerParams ca = random_controller(rng, fractional_a),
                           cb = random_controller(rng, fractional_b);
    std::vector<RefUnit> a(na), b(nb);
    for (auto* side : {&a, &b}) {
      for (auto& u : *side) {
        u = {rng.uniform(4000, 6000), rng.uniform(4000, 6000), rng.uniform(0, 1000), rng.uniform(),
             rng.uniform()};
      }
    }
    if (nb > 2) b[1] = b[0];  // coincident units exert nothing on each other
    for (auto& u : a)
      u.friend_t = friend_terms(ca, u.h, u.w), u.enemy_t = enemy_terms(cb, u.h, u.w);
    for (auto& u : b)
      u.friend_t = friend_terms(cb, u.h, u.w), u.enemy_t = enemy_terms(ca, u.h, u.w);
    auto law = [&](const ControllerParams& c, bool friends) {
      return friends ? PairLaw{c.fields[kFriendDistanceAttract], c.fields[kFriendDistanceRepel]}
                     : PairLaw{c.fields[kEnemyDistanceAttract], c.fields[kEnemyDistanceRepel]};
    };
    const PairLaw fa = law(ca, true), fb = law(cb, true), ea = law(ca, false), eb = law(cb, false);
    FieldBlock ba, bb;
    for (int i = 0; i < na; ++i) ba.push(i, a[i].x, a[i].y, a[i].z, a[i].h, a[i].w);
    for (int j = 0; j < nb; ++j) bb.push(100 + j, b[j].x, b[j].y, b[j].z, b[j].h, b[j].w);
    ba.seal(ca), bb.seal(cb);
    std::vector<double> a_felt_by_b, b_felt_by_a;
    felt_terms(ba, cb, Relation::kEnemy, a_felt_by_b);
    felt_terms(bb, ca, Relation::kEnemy, b_felt_by_a);
    for (int i = 0; i < na; ++i) {
      ASSERT_EQ(ba.friend_terms[i], a[i].friend_t);
      ASSERT_EQ(a_felt_by_b[i], a[i].enemy_t);
    }
    for (int j = 0; j < nb; ++j) ASSERT_EQ(b_felt_by_a[j], b[j].enemy_t);
    accumulate_friend_pairs(ba, fa);
    accumulate_friend_pairs(bb, fb);
    accumulate_enemy_pairs(ba, bb, ea, eb, b_felt_by_a, a_felt_by_b);

    auto check = [&](const std::vector<RefUnit>& own, const std::vector<RefUnit>& other,
                     const PairLaw& friend_law, const PairLaw& enemy_law, const FieldBlock& out) {
      for (std::size_t i = 0; i < own.size(); ++i) {
        double fx = 0, fy = 0, fz = 0, best = INFINITY;
        int nearest = -1;
        auto add = [&](const RefUnit& o, double magnitude_extra, const PairLaw& l) {
          const double dx = o.x - own[i].x, dy = o.y - own[i].y, dz = o.z - own[i].z;
          const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (d == 0) return;
          const double m = reference_law(l, d) + magnitude_extra;
          fx += m * dx / d, fy += m * dy / d, fz += m * dz / d;
        };
        for (std::size_t j = 0; j < own.size(); ++j)
          if (j != i) add(own[j], own[j].friend_t, friend_law);
        for (std::size_t j = 0; j < other.size(); ++j) {
          add(other[j], other[j].enemy_t, enemy_law);
          const double d2 = std::pow(other[j].x - own[i].x, 2) +
                            std::pow(other[j].y - own[i].y, 2) + std::pow(other[j].z - own[i].z, 2);
          if (d2 < best) best = d2, nearest = static_cast<int>(j);
        }
        const double scale = 1e-9 * (1 + std::abs(fx) + std::abs(fy) + std::abs(fz)) * 1e3;
        EXPECT_NEAR(out.fx[i], fx, scale);
        EXPECT_NEAR(out.fy[i], fy, scale);
        EXPECT_NEAR(out.fz[i], fz, scale);
        EXPECT_EQ(static_cast<int>(out.nearest[i]), nearest);
        EXPECT_NEAR(out.nearest_d2[i], best, 1e-6);
      }
    };
    check(a, b, fa, ea, ba);
    check(b, a, fb, eb, bb);
  }
}

// A block whose felt terms are all +0 (a controller without health or
// cooldown fields, as the baseline's) takes the friend kernel's shortcut: the
// pair's two directions computed once. Its forces must be the general
// kernel's bit for bit: the same block with every term -0 (x + -0 is x, so
// the same values, but not the shortcut's +0 bits) runs the general kernel.
TEST(PairKernels, ABlockWithoutFeltTermsGivesTheGeneralKernelsBits) {
  Rng rng(13);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(40));
    ControllerParams c = random_controller(rng, trial % 5 == 4);
    for (Field f :
         {kFriendHealthAttract, kFriendHealthRepel, kFriendCooldownAttract, kFriendCooldownRepel})
      c.fields[f].c = 0;
    FieldBlock shortcut;
    for (int k = 0; k < n; ++k)
      shortcut.push(k, rng.uniform(4000, 6000), rng.uniform(4000, 6000), rng.uniform(0, 1000),
                    rng.uniform(), rng.uniform());
    shortcut.seal(c);
    FieldBlock general = shortcut;
    for (double& t : general.friend_terms) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(t), 0u);
      t = -0.0;
    }
    const PairLaw law{c.fields[kFriendDistanceAttract], c.fields[kFriendDistanceRepel]};
    accumulate_friend_pairs(shortcut, law);
    accumulate_friend_pairs(general, law);
    for (int k = 0; k < n; ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(shortcut.fx[k]),
                std::bit_cast<std::uint64_t>(general.fx[k]))
          << "trial " << trial << " unit " << k;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(shortcut.fy[k]),
                std::bit_cast<std::uint64_t>(general.fy[k]));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(shortcut.fz[k]),
                std::bit_cast<std::uint64_t>(general.fz[k]));
    }
  }
}

// A side that feels nothing from the other block (no enemy distance field
// on, no felt term: the baseline's zealots against vultures) is left out of
// the enemy kernel. Every force and nearest enemy must be what the general
// kernel gives: the same blocks with that side's felt terms -0 (the same
// values, so the kernel runs in full) must give the same bits.
TEST(PairKernels, ASideThatFeelsNothingGivesTheGeneralKernelsBits) {
  Rng rng(14);
  for (int trial = 0; trial < 30; ++trial) {
    const int na = 1 + static_cast<int>(rng.below(9)), nb = 1 + static_cast<int>(rng.below(35));
    ControllerParams ca = random_controller(rng, trial % 5 == 4), cb = random_controller(rng);
    // Which side feels nothing: b (the usual case), a, or both.
    const bool a_off = trial % 3 == 1 || trial % 3 == 2, b_off = trial % 3 != 1;
    for (ControllerParams* c : {a_off ? &ca : nullptr, b_off ? &cb : nullptr}) {
      if (c == nullptr) continue;
      for (Field f : {kEnemyDistanceAttract, kEnemyDistanceRepel, kEnemyHealthAttract,
                      kEnemyHealthRepel, kEnemyCooldownAttract, kEnemyCooldownRepel})
        c->fields[f].c = 0;
    }
    FieldBlock ba, bb;
    for (int i = 0; i < na; ++i)
      ba.push(i, rng.uniform(4000, 6000), rng.uniform(4000, 6000), rng.uniform(0, 1000),
              rng.uniform(), rng.uniform());
    for (int j = 0; j < nb; ++j)
      bb.push(100 + j, rng.uniform(4000, 6000), rng.uniform(4000, 6000), rng.uniform(0, 1000),
              rng.uniform(), rng.uniform());
    ba.seal(ca), bb.seal(cb);
    // Friend forces first, as a tick has them, so the enemy kernel adds to
    // accumulators that are not zero.
    accumulate_friend_pairs(ba,
                            {ca.fields[kFriendDistanceAttract], ca.fields[kFriendDistanceRepel]});
    accumulate_friend_pairs(bb,
                            {cb.fields[kFriendDistanceAttract], cb.fields[kFriendDistanceRepel]});
    std::vector<double> a_felt_by_b, b_felt_by_a;
    felt_terms(ba, cb, Relation::kEnemy, a_felt_by_b);
    felt_terms(bb, ca, Relation::kEnemy, b_felt_by_a);
    FieldBlock ga = ba, gb = bb;
    std::vector<double> ga_felt = a_felt_by_b, gb_felt = b_felt_by_a;
    if (b_off)
      for (double& t : ga_felt) t = -0.0;  // what b feels of a's entries
    if (a_off)
      for (double& t : gb_felt) t = -0.0;  // what a feels of b's entries
    const PairLaw ea{ca.fields[kEnemyDistanceAttract], ca.fields[kEnemyDistanceRepel]};
    const PairLaw eb{cb.fields[kEnemyDistanceAttract], cb.fields[kEnemyDistanceRepel]};
    accumulate_enemy_pairs(ba, bb, ea, eb, b_felt_by_a, a_felt_by_b);
    accumulate_enemy_pairs(ga, gb, ea, eb, gb_felt, ga_felt);
    auto same = [](double u, double v) {
      return std::bit_cast<std::uint64_t>(u) == std::bit_cast<std::uint64_t>(v);
    };
    for (auto [shortcut, general] : {std::pair{&ba, &ga}, std::pair{&bb, &gb}}) {
      for (int k = 0; k < shortcut->count; ++k) {
        ASSERT_TRUE(same(shortcut->fx[k], general->fx[k])) << "trial " << trial << " entry " << k;
        ASSERT_TRUE(same(shortcut->fy[k], general->fy[k]));
        ASSERT_TRUE(same(shortcut->fz[k], general->fz[k]));
        ASSERT_TRUE(same(shortcut->nearest[k], general->nearest[k]));
        ASSERT_TRUE(same(shortcut->nearest_d2[k], general->nearest_d2[k]));
      }
    }
  }
}

// Two groups of one side steered by different blocks (a mixed side): each
// unit feels the other group with its own block's friend law and weighs the
// other group's health and cooldown with its own block; no nearest enemy is
// looked for among friends.
TEST(PairKernels, FriendsAcrossGroupsAgreeWithAReferenceLoop) {
  Rng rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const int na = 1 + static_cast<int>(rng.below(11)), nb = 1 + static_cast<int>(rng.below(11));
    const ControllerParams ca = random_controller(rng), cb = random_controller(rng);
    std::vector<RefUnit> a(na), b(nb);
    FieldBlock ba, bb;
    for (int i = 0; i < na; ++i) {
      a[i] = {rng.uniform(4000, 6000), rng.uniform(4000, 6000), rng.uniform(0, 1000), rng.uniform(),
              rng.uniform()};
      ba.push(i, a[i].x, a[i].y, a[i].z, a[i].h, a[i].w);
    }
    for (int j = 0; j < nb; ++j) {
      b[j] = {rng.uniform(4000, 6000), rng.uniform(4000, 6000), rng.uniform(0, 1000), rng.uniform(),
              rng.uniform()};
      bb.push(100 + j, b[j].x, b[j].y, b[j].z, b[j].h, b[j].w);
    }
    ba.seal(ca), bb.seal(cb);
    std::vector<double> a_felt_by_b, b_felt_by_a;
    felt_terms(ba, cb, Relation::kFriend, a_felt_by_b);
    felt_terms(bb, ca, Relation::kFriend, b_felt_by_a);
    for (int i = 0; i < na; ++i) ASSERT_EQ(a_felt_by_b[i], friend_terms(cb, a[i].h, a[i].w));
    for (int j = 0; j < nb; ++j) ASSERT_EQ(b_felt_by_a[j], friend_terms(ca, b[j].h, b[j].w));
    const PairLaw fa{ca.fields[kFriendDistanceAttract], ca.fields[kFriendDistanceRepel]};
    const PairLaw fb{cb.fields[kFriendDistanceAttract], cb.fields[kFriendDistanceRepel]};
    accumulate_friend_pairs_between(ba, bb, fa, fb, b_felt_by_a, a_felt_by_b);
    auto check = [&](const std::vector<RefUnit>& own, const std::vector<RefUnit>& other,
                     const ControllerParams& viewer, const PairLaw& law, const FieldBlock& out) {
      for (std::size_t i = 0; i < own.size(); ++i) {
        double fx = 0, fy = 0, fz = 0;
        for (const RefUnit& o : other) {
          const double dx = o.x - own[i].x, dy = o.y - own[i].y, dz = o.z - own[i].z;
          const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double m = reference_law(law, d) + friend_terms(viewer, o.h, o.w);
          fx += m * dx / d, fy += m * dy / d, fz += m * dz / d;
        }
        const double scale = 1e-9 * (1 + std::abs(fx) + std::abs(fy) + std::abs(fz)) * 1e3;
        EXPECT_NEAR(out.fx[i], fx, scale);
        EXPECT_NEAR(out.fy[i], fy, scale);
        EXPECT_NEAR(out.fz[i], fz, scale);
        EXPECT_EQ(out.nearest[i], -1.0);  // friends are never anyone's nearest enemy
      }
    };
    check(a, b, ca, fa, ba);
    check(b, a, cb, fb, bb);
  }
}

// One field switched on; where does the mover go relative to the other unit?
struct FieldCase {
  Field field;
  bool friend_field;  // the other unit is a friend (else an enemy)
  bool attract;
};

class FieldSign : public ::testing::TestWithParam<FieldCase> {};

TEST_P(FieldSign, AttractionApproachesRepulsionRetreats) {
  const FieldCase fc = GetParam();
  ControllerParams mover = test::zero_controller(TargetRule::kNearestEnemy);
  mover.fields[fc.field] = {1000, 0};
  SkirmishModel model = test::paper_model(mover, test::zero_controller());
  model.types.push_back(test::dummy_type(1e9));
  const int vulture = find_unit_type(model.types, "FVulture");
  const int dummy = static_cast<int>(model.types.size()) - 1;
  std::vector<UnitPlacement> units;
  units.push_back(place(kPlayer, vulture, 5000, 5000, 500));
  if (fc.friend_field) {
    units.push_back(place(kPlayer, dummy, 5300, 5400, 600));
    units.push_back(place(kOpponent, dummy, 9000, 9000, 500));  // exerts nothing
  } else {
    units.push_back(place(kOpponent, dummy, 5300, 5400, 600));
  }
  Skirmish skirmish(model, units);
  const double before = distance(skirmish.state(), 0, 1);
  for (int t = 0; t < 50; ++t) skirmish.step();
  const double after = distance(skirmish.state(), 0, 1);
  if (fc.attract) {
    EXPECT_LT(after, before - 100) << kFieldNames[fc.field];
  } else {
    EXPECT_GT(after, before + 100) << kFieldNames[fc.field];
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllThirteen, FieldSign,
    ::testing::Values(
        FieldCase{kFriendDistanceAttract, true, true}, FieldCase{kFriendDistanceRepel, true, false},
        FieldCase{kEnemyDistanceAttract, false, true}, FieldCase{kEnemyDistanceRepel, false, false},
        FieldCase{kFriendHealthAttract, true, true}, FieldCase{kFriendHealthRepel, true, false},
        FieldCase{kEnemyHealthAttract, false, true}, FieldCase{kEnemyHealthRepel, false, false},
        FieldCase{kFriendCooldownAttract, true, true}, FieldCase{kFriendCooldownRepel, true, false},
        FieldCase{kEnemyCooldownAttract, false, true}, FieldCase{kEnemyCooldownRepel, false, false},
        FieldCase{kTarget, false, true}),
    [](const auto& info) { return std::string(kFieldNames[info.param.field]); });

TEST(FieldSign, NegativeTargetCoefficientRepels) {
  ControllerParams mover = test::zero_controller(TargetRule::kNearestEnemy);
  mover.fields[kTarget] = {-1000, 0};
  SkirmishModel model = test::paper_model(mover, test::zero_controller());
  model.types.push_back(test::dummy_type(1e9));
  const int dummy = static_cast<int>(model.types.size()) - 1;
  const std::vector<UnitPlacement> units = {place(kPlayer, 0, 5000, 5000, 500),
                                            place(kOpponent, dummy, 5300, 5400, 600)};
  Skirmish skirmish(model, units);
  const double before = distance(skirmish.state(), 0, 1);
  for (int t = 0; t < 50; ++t) skirmish.step();
  EXPECT_GT(distance(skirmish.state(), 0, 1), before + 100);
}

TEST(FieldTerms, HealthAndCooldownUseBoundedBases) {
  ControllerParams p = test::zero_controller();
  p.fields[kFriendHealthAttract] = {3, 2};    // 3 (1 + h)^2
  p.fields[kFriendCooldownRepel] = {5, -1};   // - 5 (1 + w)^-1
  p.fields[kEnemyHealthRepel] = {7, 1};       // - 7 (1 + h)
  p.fields[kEnemyCooldownAttract] = {11, 3};  // 11 (1 + w)^3
  EXPECT_NEAR(friend_terms(p, 0.5, 0.25), 3 * 2.25 - 5 / 1.25, 1e-12);
  EXPECT_NEAR(enemy_terms(p, 0.5, 0.25), -7 * 1.5 + 11 * std::pow(1.25, 3), 1e-12);
}

// FastEcslent's micro.cpp: c / (d + 1)^e along the direction from the
// target to the unit, so a positive c pushes the unit away.
TEST(TargetLaw, FastEcslentIsInverseRawDistanceAwayFromTheTarget) {
  for (const double e : {1.0, 0.5, -2.0}) {
    FieldBlock b;
    b.push(0, 1000, 0, 0, 1, 0);
    ControllerParams c;
    b.seal(c);
    b.target_x[0] = 0, b.target_y[0] = 0, b.target_z[0] = 0, b.target_on[0] = 1;
    add_target_field(b, {2500, e}, TargetLaw::kFastEcslent);
    EXPECT_NEAR(b.fx[0], 2500 / std::pow(1001.0, e), 1e-9 * std::abs(b.fx[0]) + 1e-15) << e;
    EXPECT_EQ(b.fy[0], 0.0);
    FieldBlock bounded = b;
    bounded.fx[0] = 0;
    add_target_field(bounded, {2500, e}, TargetLaw::kBounded);
    EXPECT_NEAR(bounded.fx[0], -2500 * std::pow(2.0, e), 1e-9 * 2500 * std::pow(2.0, e)) << e;
  }
}

TEST(FieldTerms, FractionalExponentsUsePow) {
  EXPECT_EQ(distance_law({8000, -0.5}, 1000), 8000 * std::pow(2.0, -0.5));
  EXPECT_EQ(field_power(1.5, 1 / 1.5, 3.0), integer_power(1.5, 1 / 1.5, 3));
}

// The table remembers std::pow's own values: the same bits on a first call
// and on a repeat, for bases shared by several exponents (a health base
// under attract and repel), and after far more keys than it has slots.
TEST(FieldTerms, RepeatedPowIsStdPowBitForBit) {
  Rng rng(21);
  std::vector<double> bases, exponents;
  for (int k = 0; k < 40; ++k) bases.push_back(1.0 + rng.uniform());
  for (int k = 0; k < 16; ++k) exponents.push_back(-7 + 0.9375 * k);  // FastEcslent's decoder
  for (int round = 0; round < 3; ++round) {
    for (int k = 0; k < 20000; ++k) {
      const double x = bases[rng.below(bases.size())], e = exponents[rng.below(exponents.size())];
      ASSERT_EQ(repeated_pow(x, e), std::pow(x, e)) << x << " " << e;
    }
    // 5000 keys seen once each, then the repeating ones again.
    for (int k = 0; k < 5000; ++k) {
      const double x = 1.0 + rng.uniform(), e = rng.uniform(-7, 8);
      ASSERT_EQ(repeated_pow(x, e), std::pow(x, e));
    }
  }
  for (const double x : bases) {
    ASSERT_EQ(repeated_pow(x, 0.5), std::pow(x, 0.5));
    ASSERT_EQ(repeated_pow(x, -0.5), std::pow(x, -0.5));
  }
}

TEST(FieldTerms, DistanceLawUsesOnePlusDOverAThousand) {
  EXPECT_NEAR(distance_law({2, 3}, 500), 2 * std::pow(1.5, 3), 1e-12);
  EXPECT_NEAR(distance_law({-4, -7}, 0), -4, 1e-12);
}

}  // namespace
}  // namespace micro3d
