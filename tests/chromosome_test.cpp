// The 226-bit layout: every gene at both ends of its range, bit order,
// parsing and the encode/decode round trip.
#include <gtest/gtest.h>

#include <string>

#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

// Writes `value` (most significant bit first) into bits [first, first + width).
void set_bits(Chromosome& c, int first, int width, unsigned value) {
  for (int k = 0; k < width; ++k) c[first + k] = (value >> (width - 1 - k)) & 1u;
}

constexpr int kImStart = kFieldCount * kFieldBits;

TEST(Chromosome, AllZerosDecodesToTheBottomOfEveryRange) {
  const ControllerParams p = decode(Chromosome{});
  for (const auto& f : p.fields) {
    EXPECT_EQ(f.c, -10000.0);
    EXPECT_EQ(f.e, -7);
  }
  EXPECT_EQ(p.im.radius, 0);
  EXPECT_EQ(p.im.falloff, 0.0);
  EXPECT_EQ(p.im.w_health, 0.0);
  EXPECT_EQ(p.im.w_cooldown, 0.0);
  EXPECT_EQ(p.im.w_const, 0.0);
  EXPECT_EQ(p.target, TargetRule::kInfluenceMap);
}

TEST(Chromosome, AllOnesDecodesToTheTopOfEveryRange) {
  Chromosome c;
  c.fill(1);
  const ControllerParams p = decode(c);
  for (const auto& f : p.fields) {
    EXPECT_EQ(f.c, 10000.0);
    EXPECT_EQ(f.e, 8);
  }
  EXPECT_EQ(p.im.radius, 8);
  EXPECT_EQ(p.im.falloff, 1.0);
  EXPECT_EQ(p.im.w_health, 1.0);
  EXPECT_EQ(p.im.w_cooldown, 1.0);
  EXPECT_EQ(p.im.w_const, 8.0);
}

TEST(Chromosome, EachFieldOccupiesItsOwnSixteenBitsMostSignificantFirst) {
  for (int f = 0; f < kFieldCount; ++f) {
    Chromosome c{};
    // c code 2048 (top bit only) and e code 1 (lowest bit only).
    c[f * kFieldBits] = 1;
    c[f * kFieldBits + kFieldBits - 1] = 1;
    const ControllerParams p = decode(c);
    for (int g = 0; g < kFieldCount; ++g) {
      if (g == f) {
        EXPECT_DOUBLE_EQ(p.fields[g].c, -10000.0 + 20000.0 * 2048.0 / 4095.0) << "field " << g;
        EXPECT_EQ(p.fields[g].e, -6) << "field " << g;
      } else {
        EXPECT_EQ(p.fields[g].c, -10000.0) << "field " << g;
        EXPECT_EQ(p.fields[g].e, -7) << "field " << g;
      }
    }
  }
}

TEST(Chromosome, CoefficientIsLinearInItsCode) {
  Chromosome c{};
  set_bits(c, 0, 12, 4095 / 2);  // 2047: just below the middle
  EXPECT_NEAR(decode(c).fields[0].c, -10000.0 + 20000.0 * 2047 / 4095, 1e-9);
  set_bits(c, 0, 12, 1);
  EXPECT_NEAR(decode(c).fields[0].c, -10000.0 + 20000.0 / 4095, 1e-9);
}

TEST(Chromosome, ExponentCodesMapOntoMinusSevenToEight) {
  for (unsigned code = 0; code < 16; ++code) {
    Chromosome c{};
    set_bits(c, 12, 4, code);
    EXPECT_EQ(decode(c).fields[0].e, static_cast<int>(code) - 7);
  }
}

TEST(Chromosome, InfluenceMapGenesSitAfterTheFieldsInPaperOrder) {
  // r: 4 bits, I_f: 4 bits, w1: 3 bits, w2: 3 bits, w3: 4 bits.
  const int expected_r[16] = {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8};
  for (unsigned code = 0; code < 16; ++code) {
    Chromosome c{};
    set_bits(c, kImStart, 4, code);
    EXPECT_EQ(decode(c).im.radius, expected_r[code]) << "code " << code;
  }
  Chromosome c{};
  set_bits(c, kImStart + 4, 4, 15);
  EXPECT_EQ(decode(c).im.falloff, 1.0);
  EXPECT_EQ(decode(c).im.radius, 0);
  c = Chromosome{};
  set_bits(c, kImStart + 8, 3, 7);
  EXPECT_EQ(decode(c).im.w_health, 1.0);
  EXPECT_EQ(decode(c).im.w_cooldown, 0.0);
  c = Chromosome{};
  set_bits(c, kImStart + 11, 3, 7);
  EXPECT_EQ(decode(c).im.w_cooldown, 1.0);
  EXPECT_EQ(decode(c).im.w_health, 0.0);
  c = Chromosome{};
  set_bits(c, kImStart + 14, 4, 15);
  EXPECT_EQ(decode(c).im.w_const, 8.0);
  set_bits(c, kImStart + 14, 4, 1);
  EXPECT_DOUBLE_EQ(decode(c).im.w_const, 8.0 / 15.0);
  EXPECT_EQ(kImStart + 18, kChromosomeBits);
}

TEST(Chromosome, StringRoundTrip) {
  Rng rng(42);
  Chromosome c;
  for (auto& b : c) b = static_cast<std::uint8_t>(rng.next() >> 63);
  EXPECT_EQ(parse_chromosome(to_string(c)), c);
}

TEST(Chromosome, EncodeInvertsDecode) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Chromosome c;
    for (auto& b : c) b = static_cast<std::uint8_t>(rng.next() >> 63);
    const ControllerParams p = decode(c);
    const ControllerParams q = decode(encode(p));
    for (int f = 0; f < kFieldCount; ++f) {
      EXPECT_EQ(p.fields[f].c, q.fields[f].c);
      EXPECT_EQ(p.fields[f].e, q.fields[f].e);
    }
    EXPECT_EQ(p.im.radius, q.im.radius);
    EXPECT_EQ(p.im.falloff, q.im.falloff);
    EXPECT_EQ(p.im.w_health, q.im.w_health);
    EXPECT_EQ(p.im.w_cooldown, q.im.w_cooldown);
    EXPECT_EQ(p.im.w_const, q.im.w_const);
  }
}

TEST(Chromosome, WrongLengthIsRejectedWithTheLength) {
  try {
    parse_chromosome(std::string(225, '0'));
    FAIL() << "accepted 225 characters";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("got 225"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_chromosome(std::string(227, '1')), InputError);
  EXPECT_THROW(parse_chromosome(""), InputError);
}

TEST(Chromosome, OtherCharactersAreRejectedWithThePosition) {
  std::string s(226, '0');
  s[99] = '2';
  try {
    parse_chromosome(s);
    FAIL() << "accepted a '2'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("character 100"), std::string::npos) << e.what();
  }
  s[99] = ' ';
  EXPECT_THROW(parse_chromosome(s), InputError);
}

TEST(Chromosome, FastEcslentDecoderReadsLeastSignificantBitFirst) {
  Chromosome c{};
  c[0] = 1;                                           // c1: code 1 (LSB first)
  c[12] = 1;                                          // e1: code 1
  for (int k = 204; k < 208; ++k) c[k] = 1;           // e13: code 15
  c[kImStart] = c[kImStart + 1] = 1;                  // r: 3 bits, code 3
  c[kImStart + 5] = 1;                                // falloff: 3 bits, code 4
  c[kImStart + 6] = 1;                                // w1: 4 bits, code 1
  c[kImStart + 13] = 1;                               // w2: 4 bits, code 8
  for (int k = 14; k < 18; ++k) c[kImStart + k] = 1;  // w3: 4 bits, code 15
  const ControllerParams fe = decode(c, {ChromosomeDecoder::kFastEcslent, TargetLaw::kBounded});
  EXPECT_EQ(fe.fields[0].c, -10000.0 + 20000.0 / 4096);
  EXPECT_EQ(fe.fields[0].e, 6.0625);  // FastEcslent's -7 + 0.9375 in c / x^e, negated
  EXPECT_EQ(fe.fields[1].c, -10000.0);
  EXPECT_EQ(fe.fields[1].e, 7.0);  // code 0: -7 there
  EXPECT_EQ(fe.fields[kTarget].e, -7.0625);
  EXPECT_EQ(fe.im.radius, 3);
  EXPECT_EQ(fe.im.falloff, 0.5);
  EXPECT_EQ(fe.im.w_health, 1.0 / 16);
  EXPECT_EQ(fe.im.w_cooldown, 0.5);
  EXPECT_EQ(fe.im.w_const, 7.5);
  EXPECT_EQ(fe.target, TargetRule::kInfluenceMap);
  // Under the fastecslent target law the target's e is FastEcslent's own.
  EXPECT_EQ(decode(c, {ChromosomeDecoder::kFastEcslent, TargetLaw::kFastEcslent}).fields[kTarget].e,
            7.0625);
  // The paper's reading of the same bits: most significant bit first.
  const ControllerParams paper = decode(c, {});
  EXPECT_EQ(paper.fields[0].c, decode(c).fields[0].c);
  EXPECT_NEAR(paper.fields[0].c, -10000.0 + 20000.0 * 2048 / 4095, 1e-9);
  EXPECT_EQ(paper.fields[0].e, 1.0);  // code 8
  EXPECT_EQ(paper.fields[kTarget].e, 8.0);
  EXPECT_EQ(paper.im.radius, 6);  // 1100: code 12
}

}  // namespace
}  // namespace micro3d
