#pragma once
// The paper's 226-bit chromosome and its decoding into controller parameters.
// Layout (most significant bit first within each field), see docs/MODEL.md:
//   13 x [ c: 12 bits onto [-10000, 10000] linearly | e: 4 bits onto -7..8 ]
//   r: 4 bits (0..15 onto 0..8, rounded) | I_f: 4 bits onto [0, 1]
//   w1: 3 bits onto [0, 1] | w2: 3 bits onto [0, 1] | w3: 4 bits onto [0, 8]
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/controller.hpp"
#include "sim/world.hpp"

namespace micro3d {

inline constexpr int kCoefficientBits = 12;
inline constexpr int kExponentBits = 4;
inline constexpr int kFieldBits = kCoefficientBits + kExponentBits;
inline constexpr int kRadiusBits = 4, kFalloffBits = 4, kWeightBits = 3, kConstBits = 4;
inline constexpr int kImBits = kRadiusBits + kFalloffBits + 2 * kWeightBits + kConstBits;
inline constexpr int kChromosomeBits = kFieldCount * kFieldBits + kImBits;
static_assert(kChromosomeBits == 226);

using Chromosome = std::array<std::uint8_t, kChromosomeBits>;  // each element 0 or 1

// Parses a string of exactly 226 '0'/'1' characters; throws InputError naming
// the first offending position otherwise.
Chromosome parse_chromosome(std::string_view text);
std::string to_string(const Chromosome& chromosome);

// How genes become parameters: world.yaml's decoder, and its target law,
// which decides the sign of FastEcslent's target exponent here (the
// fastecslent target law reads (c, e) as FastEcslent's c / (d + 1)^e; every
// other field is micro3d's c x^e, so FastEcslent's e is negated).
struct ChromosomeReading {
  ChromosomeDecoder decoder = ChromosomeDecoder::kPaper;
  TargetLaw target_law = TargetLaw::kBounded;
};
ChromosomeReading chromosome_reading(const WorldSpec& world);

// Decodes with the influence-map target rule (the paper's evolved player);
// the one-argument form reads as the paper does.
ControllerParams decode(const Chromosome& chromosome);
ControllerParams decode(const Chromosome& chromosome, const ChromosomeReading& reading);
// The chromosome whose decoding is nearest to `params` (each gene rounded to
// its nearest code) under the paper's reading; decode(encode(decode(x))) ==
// decode(x).
Chromosome encode(const ControllerParams& params);

// A side with several unit types (its composition, sim/scenario.hpp's
// side_composition) is steered by a chromosome of one 226-bit block per
// type, concatenated in the composition's order (docs/MODEL.md, "Mixed
// sides"). The one-type chromosome is the paper's.
int chromosome_bits(int type_count);
// Parses 226 k characters of '0'/'1' (k >= 1); throws InputError otherwise.
std::vector<std::uint8_t> parse_chromosome_blocks(std::string_view text);
std::string bits_to_string(std::span<const std::uint8_t> bits);
// Block k of `bits` decodes into the block of composition[k]. An empty
// composition takes one block, for every type. Throws InputError when the
// length is not chromosome_bits(composition.size()).
SideController decode_side(std::span<const std::uint8_t> bits, std::span<const int> composition,
                           const ChromosomeReading& reading);

}  // namespace micro3d
