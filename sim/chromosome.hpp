#pragma once
// The paper's 226-bit chromosome and its decoding into controller parameters.
// Layout (most significant bit first within each field), see docs/MODEL.md:
//   13 x [ c: 12 bits onto [-10000, 10000] linearly | e: 4 bits onto -7..8 ]
//   r: 4 bits (0..15 onto 0..8, rounded) | I_f: 4 bits onto [0, 1]
//   w1: 3 bits onto [0, 1] | w2: 3 bits onto [0, 1] | w3: 4 bits onto [0, 8]
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/controller.hpp"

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

// Decodes with the influence-map target rule (the paper's evolved player).
ControllerParams decode(const Chromosome& chromosome);
// The chromosome whose decoding is nearest to `params` (each gene rounded to
// its nearest code); decode(encode(decode(x))) == decode(x).
Chromosome encode(const ControllerParams& params);

}  // namespace micro3d
