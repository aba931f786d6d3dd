// Sides of several unit types (docs/MODEL.md, "Mixed sides"): the chromosome
// layout, the shipped mixed scenarios, parameter files with a block per
// type, and skirmishes where each type follows its own block.
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "loaders/controller_writer.hpp"
#include "sim/chromosome.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

using test::paper_config;

std::vector<std::uint8_t> random_bits(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::uint8_t> bits(n);
  for (auto& b : bits) b = static_cast<std::uint8_t>(rng.next() >> 63);
  return bits;
}

bool same_params(const ControllerParams& a, const ControllerParams& b) {
  for (int f = 0; f < kFieldCount; ++f)
    if (a.fields[f].c != b.fields[f].c || a.fields[f].e != b.fields[f].e) return false;
  return a.target == b.target && a.im.radius == b.im.radius && a.im.falloff == b.im.falloff &&
         a.im.w_health == b.im.w_health && a.im.w_cooldown == b.im.w_cooldown &&
         a.im.w_const == b.im.w_const;
}

Chromosome block(const std::vector<std::uint8_t>& bits, int k) {
  Chromosome c{};
  std::copy_n(bits.begin() + k * kChromosomeBits, kChromosomeBits, c.begin());
  return c;
}

TEST(MixedChromosome, OneBlockPerTypeInCompositionOrder) {
  EXPECT_EQ(chromosome_bits(1), 226);
  EXPECT_EQ(chromosome_bits(3), 678);
  const std::vector<std::uint8_t> bits = random_bits(chromosome_bits(3), 5);
  const std::vector<int> composition = {4, 1, 7};
  const SideController side = decode_side(bits, composition, {});
  ASSERT_EQ(side.blocks.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(side.blocks[k].unit_type, composition[k]);
    EXPECT_TRUE(same_params(side.blocks[k].params, decode(block(bits, k)))) << "block " << k;
  }
  EXPECT_EQ(side.block_index(1), 1);
  EXPECT_EQ(side.block_index(2), -1);  // no block for a type not in the composition
}

TEST(MixedChromosome, OneTypeIsThePapersChromosome) {
  const std::vector<std::uint8_t> bits = random_bits(kChromosomeBits, 9);
  const SideController every = decode_side(bits, {}, {});
  ASSERT_EQ(every.blocks.size(), 1u);
  EXPECT_EQ(every.blocks[0].unit_type, kEveryType);
  EXPECT_TRUE(same_params(every.blocks[0].params, decode(block(bits, 0))));
  EXPECT_EQ(every.block_index(0), 0);
  EXPECT_EQ(every.block_index(5), 0);
  EXPECT_EQ(parse_chromosome_blocks(bits_to_string(bits)), bits);
}

TEST(MixedChromosome, LengthsThatDoNotFitAreErrors) {
  const std::vector<int> two = {0, 1};
  EXPECT_THROW(decode_side(random_bits(kChromosomeBits, 1), two, {}), InputError);
  EXPECT_THROW(decode_side(random_bits(3 * kChromosomeBits, 1), two, {}), InputError);
  EXPECT_THROW(parse_chromosome_blocks(std::string(300, '0')), InputError);
  EXPECT_THROW(parse_chromosome_blocks(""), InputError);
  EXPECT_THROW(parse_chromosome_blocks(std::string(225, '0') + "2"), InputError);
}

TEST(MixedScenarios, ShippedCompositionsCountsAndGeometry) {
  const SimConfig& c = paper_config();
  const int vulture = find_unit_type(c.units, "FVulture");
  const int zealot = find_unit_type(c.units, "FZealot");
  for (const char* name : {"mixed-clumps", "mixed-clump-in-cloud"}) {
    const ScenarioSpec& sc = find_scenario(c, name);
    for (int side = 0; side < kSideCount; ++side) {
      const SideComposition comp = side_composition(sc, side);
      EXPECT_EQ(comp.types, (std::vector<int>{vulture, zealot})) << name;
      EXPECT_EQ(comp.counts, (std::vector<int>{3, 10})) << name;
    }
    const std::vector<UnitPlacement> units = place_units(sc, 4);
    ASSERT_EQ(units.size(), 26u);
    for (std::size_t i = 0; i < units.size(); ++i) {
      const bool first_side = i < 13;
      EXPECT_EQ(units[i].side, first_side ? kPlayer : kOpponent);
      EXPECT_EQ(units[i].unit_type, (i % 13) < 3 ? vulture : zealot);
    }
  }
  // Two clumps of radius 400 around x = 4000 and x = 6000.
  for (const UnitPlacement& u : place_units(find_scenario(c, "mixed-clumps"), 4)) {
    const Eigen::Vector3d centre(u.side == kPlayer ? 4000 : 6000, 5000, 500);
    EXPECT_LE((u.position - centre).norm(), 400.0);
  }
  // A clump of radius 200 inside a shell of radius 500 +/- 10.
  for (const UnitPlacement& u : place_units(find_scenario(c, "mixed-clump-in-cloud"), 4)) {
    const double r = (u.position - Eigen::Vector3d(5000, 5000, 500)).norm();
    if (u.side == kPlayer) {
      EXPECT_LE(r, 200.0);
    } else {
      EXPECT_NEAR(r, 500.0, 10.0);
    }
  }
}

TEST(MixedParameterFiles, TypesFormChromosomeBlocksAndRoundTrip) {
  const SimConfig& c = paper_config();
  const int vulture = find_unit_type(c.units, "FVulture");
  const int zealot = find_unit_type(c.units, "FZealot");
  const std::vector<int> composition = {vulture, zealot};
  const std::string a = bits_to_string(random_bits(kChromosomeBits, 2));
  const std::string b = bits_to_string(random_bits(kChromosomeBits, 3));
  const std::string text = "types:\n  FZealot: {chromosome: \"" + b +
                           "\", target: nearest-enemy}\n  FVulture: {chromosome: \"" + a + "\"}\n";
  const SideController side = parse_side_controller("t.yaml", text, c.units, composition, {});
  ASSERT_EQ(side.blocks.size(), 2u);
  const ControllerParams& zb = side.blocks[side.block_index(zealot)].params;
  EXPECT_EQ(zb.target, TargetRule::kNearestEnemy);
  EXPECT_EQ(zb.fields[0].c, decode(parse_chromosome(b)).fields[0].c);
  EXPECT_TRUE(
      same_params(side.blocks[side.block_index(vulture)].params, decode(parse_chromosome(a))));
  // The writer's text reads back to the same blocks.
  const SideController again = parse_side_controller(
      "again.yaml", side_controller_yaml(side, c.units), c.units, composition, {});
  ASSERT_EQ(again.blocks.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(again.blocks[k].unit_type, side.blocks[k].unit_type);
    EXPECT_TRUE(same_params(again.blocks[k].params, side.blocks[k].params));
  }
  // A 452-bit chromosome follows the composition.
  const SideController joined =
      parse_side_controller("j.yaml", "chromosome: \"" + a + b + "\"\n", c.units, composition, {});
  EXPECT_TRUE(
      same_params(joined.blocks[joined.block_index(zealot)].params, decode(parse_chromosome(b))));
}

TEST(MixedParameterFiles, ErrorsNameTheFileAndKey) {
  const SimConfig& c = paper_config();
  const std::vector<int> both = {find_unit_type(c.units, "FVulture"),
                                 find_unit_type(c.units, "FZealot")};
  const std::string a = bits_to_string(random_bits(kChromosomeBits, 2));
  auto message = [&](const std::string& text, std::vector<int> composition) {
    try {
      parse_side_controller("bad.yaml", text, c.units, composition, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("types:\n  Dragoon: {chromosome: \"" + a + "\"}\n", both).find("Dragoon"),
            std::string::npos);
  EXPECT_NE(message("types:\n  FVulture: {chromosome: \"" + a + "\"}\n", both).find("FZealot"),
            std::string::npos);
  EXPECT_NE(message("chromosome: \"" + a + a + "\"\n", {both[0]}).find("bad.yaml:1"),
            std::string::npos);
}

// Both sides 3 FVultures + 10 FZealots; each side's types with blocks `pv`
// (vultures) and `pz` (zealots).
Outcome mixed_skirmish(const SideController& player, const SideController& opponent, int ticks,
                       SkirmishState* end = nullptr) {
  const SimConfig& c = paper_config();
  SkirmishModel model;
  model.world = c.world;
  model.world.tick_limit = ticks;
  model.types = c.units;
  model.controllers = {player, opponent};
  const std::vector<UnitPlacement> units = place_units(find_scenario(c, "mixed-clumps"), 11);
  Skirmish s(model, units);
  const Outcome o = s.run();
  if (end) *end = s.state();
  return o;
}

SideController typed(const ControllerParams& vulture, const ControllerParams& zealot) {
  const SimConfig& c = paper_config();
  SideController side;
  side.blocks = {{find_unit_type(c.units, "FVulture"), vulture},
                 {find_unit_type(c.units, "FZealot"), zealot}};
  return side;
}

// Two blocks with the same parameters steer as one block for every type: the
// same skirmish up to the order of floating-point sums. A random chromosome's
// fields reach 10^4 (1 + d / 1000)^8 and cancel, so rounding differences grow
// fast: it is compared after one tick (every field, the influence-map
// target); the baseline over 200 ticks (its first kills on both sides).
void expect_same_positions(const SkirmishState& one, const SkirmishState& two, double tolerance) {
  ASSERT_EQ(one.unit_count, two.unit_count);
  for (int i = 0; i < one.unit_count; ++i) {
    EXPECT_NEAR(one.px[i], two.px[i], tolerance) << i;
    EXPECT_NEAR(one.py[i], two.py[i], tolerance) << i;
    EXPECT_NEAR(one.pz[i], two.pz[i], tolerance) << i;
    EXPECT_EQ(one.alive[i], two.alive[i]) << i;
  }
}

TEST(MixedSkirmish, TwoEqualBlocksMatchOneBlockForEveryType) {
  const ControllerParams p = decode(parse_chromosome(bits_to_string(random_bits(226, 21))));
  const ControllerParams& base = paper_config().baseline;
  SkirmishState one, two;
  mixed_skirmish(SideController(p), SideController(base), 1, &one);
  mixed_skirmish(typed(p, p), typed(base, base), 1, &two);
  expect_same_positions(one, two, 1e-6);
  const Outcome a = mixed_skirmish(SideController(base), SideController(base), 200, &one);
  const Outcome b = mixed_skirmish(typed(base, base), typed(base, base), 200, &two);
  expect_same_positions(one, two, 1e-6);
  EXPECT_NEAR(a.damage_done, b.damage_done, 1e-12);
}

// Each type follows its own block: zealots told to flee keep away while the
// vultures of the same side, on the baseline, close in.
TEST(MixedSkirmish, EachTypeFollowsItsOwnBlock) {
  const SimConfig& c = paper_config();
  ControllerParams flee = test::zero_controller(TargetRule::kNearestEnemy);
  flee.fields[kTarget] = {-1000, 0};  // pushed away from the nearest enemy
  const SideController player = typed(c.baseline, flee);
  SkirmishState end;
  mixed_skirmish(player, SideController(test::zero_controller()), 200, &end);
  const int zealot = find_unit_type(c.units, "FZealot");
  double vulture_x = 0, zealot_x = 0;
  int nv = 0, nz = 0;
  for (int i = end.side_begin[kPlayer]; i < end.side_end[kPlayer]; ++i) {
    if (end.type[i] == zealot)
      zealot_x += end.px[i], ++nz;
    else
      vulture_x += end.px[i], ++nv;
  }
  // The opponent (which does not move) is at x = 6000, the player started at 4000.
  EXPECT_GT(vulture_x / nv, 4600.0);
  EXPECT_LT(zealot_x / nz, 3600.0);
}

TEST(MixedSkirmish, ATypeWithoutABlockIsAnError) {
  const SimConfig& c = paper_config();
  SideController vultures_only;
  vultures_only.blocks = {{find_unit_type(c.units, "FVulture"), c.baseline}};
  EXPECT_THROW(mixed_skirmish(vultures_only, SideController(c.baseline), 5), InputError);
}

TEST(MixedSkirmish, OwnMapOwnershipNeedsOneBlockPerSide) {
  const SimConfig& c = paper_config();
  SkirmishModel model;
  model.world = c.world;
  model.world.im_ownership = InfluenceOwnership::kOwnMap;
  model.types = c.units;
  model.controllers = {typed(c.baseline, c.baseline), SideController(c.baseline)};
  const std::vector<UnitPlacement> units = place_units(find_scenario(c, "mixed-clumps"), 1);
  EXPECT_THROW(Skirmish(model, units), InputError);
}

}  // namespace
}  // namespace micro3d
