#include "sim/chromosome.hpp"

#include <algorithm>
#include <cmath>

#include "base/input_error.hpp"

namespace micro3d {
namespace {

class BitReader {
 public:
  explicit BitReader(const Chromosome& c) : c_(c) {}
  unsigned take(int bits) {
    unsigned v = 0;
    for (int k = 0; k < bits; ++k) v = (v << 1) | c_[pos_++];
    return v;
  }

 private:
  const Chromosome& c_;
  int pos_ = 0;
};

class BitWriter {
 public:
  explicit BitWriter(Chromosome& c) : c_(c) {}
  void put(unsigned value, int bits) {
    for (int k = bits - 1; k >= 0; --k) c_[pos_++] = static_cast<std::uint8_t>((value >> k) & 1u);
  }

 private:
  Chromosome& c_;
  int pos_ = 0;
};

constexpr unsigned max_code(int bits) {
  return (1u << bits) - 1u;
}

// Linear map of a code onto [lo, hi]; code 0 gives lo and the top code gives hi exactly.
double unit_map(unsigned code, int bits, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(code) / static_cast<double>(max_code(bits));
}

// r: codes 0..15 onto 0..8 cells, rounded half up (15 does not divide 8).
int radius_of_code(unsigned code) {
  return static_cast<int>((code * 16u + max_code(kRadiusBits)) / (2u * max_code(kRadiusBits)));
}

unsigned nearest_code(double value, int bits, double lo, double hi) {
  const double t = (value - lo) / (hi - lo) * static_cast<double>(max_code(bits));
  return static_cast<unsigned>(std::clamp(std::lround(t), 0l, static_cast<long>(max_code(bits))));
}

}  // namespace

Chromosome parse_chromosome(std::string_view text) {
  if (text.size() != static_cast<std::size_t>(kChromosomeBits)) {
    throw InputError("chromosome: expected " + std::to_string(kChromosomeBits) +
                     " characters of 0/1, got " + std::to_string(text.size()));
  }
  Chromosome c{};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '0' && text[i] != '1') {
      throw InputError("chromosome: character " + std::to_string(i + 1) + " is not 0 or 1");
    }
    c[i] = static_cast<std::uint8_t>(text[i] - '0');
  }
  return c;
}

std::string to_string(const Chromosome& chromosome) {
  std::string s(chromosome.size(), '0');
  for (std::size_t i = 0; i < chromosome.size(); ++i) s[i] = chromosome[i] ? '1' : '0';
  return s;
}

namespace {

// FastEcslent's gene: bits [start, start + bits) least significant first,
// code k onto lo + k (hi - lo) / 2^bits (the top of the range is never
// reached). All its values are exact in double.
double fastecslent_gene(const Chromosome& c, int start, int bits, double lo, double hi) {
  unsigned code = 0;
  for (int k = 0; k < bits; ++k) code |= static_cast<unsigned>(c[start + k]) << k;
  return lo + (hi - lo) / static_cast<double>(1u << bits) * static_cast<double>(code);
}

// gameMgr.cpp's extractParametersFromChromosome: the 13 (c, e) genes in the
// paper's order and split, then r, falloff, w1, w2, w3 in 3 + 3 + 4 + 4 + 4
// bits. Its fields are c / x^e, micro3d's c x^-e, except the target field
// under the fastecslent target law, which reads e as FastEcslent does.
ControllerParams decode_fastecslent(const Chromosome& c, TargetLaw target_law) {
  ControllerParams p;
  for (int f = 0; f < kFieldCount; ++f) {
    const int at = f * kFieldBits;
    p.fields[f].c = fastecslent_gene(c, at, kCoefficientBits, -kMaxCoefficient, kMaxCoefficient);
    const double e =
        fastecslent_gene(c, at + kCoefficientBits, kExponentBits, kMinExponent, kMaxExponent);
    const bool as_is = f == kTarget && target_law == TargetLaw::kFastEcslent;
    p.fields[f].e = as_is ? e : -e;
  }
  const int im = kFieldCount * kFieldBits;
  p.im.radius = static_cast<int>(fastecslent_gene(c, im, 3, 0, 8));
  p.im.falloff = fastecslent_gene(c, im + 3, 3, 0, 1);
  p.im.w_health = fastecslent_gene(c, im + 6, 4, 0, 1);
  p.im.w_cooldown = fastecslent_gene(c, im + 10, 4, 0, 1);
  p.im.w_const = fastecslent_gene(c, im + 14, 4, 0, 8);
  p.target = TargetRule::kInfluenceMap;
  return p;
}

}  // namespace

ChromosomeReading chromosome_reading(const WorldSpec& world) {
  return {world.chromosome_decoder, world.target_law};
}

ControllerParams decode(const Chromosome& chromosome, const ChromosomeReading& reading) {
  if (reading.decoder == ChromosomeDecoder::kFastEcslent)
    return decode_fastecslent(chromosome, reading.target_law);
  return decode(chromosome);
}

ControllerParams decode(const Chromosome& chromosome) {
  BitReader in(chromosome);
  ControllerParams p;
  for (auto& f : p.fields) {
    f.c = unit_map(in.take(kCoefficientBits), kCoefficientBits, -kMaxCoefficient, kMaxCoefficient);
    f.e = kMinExponent + static_cast<int>(in.take(kExponentBits));
  }
  p.im.radius = radius_of_code(in.take(kRadiusBits));
  p.im.falloff = unit_map(in.take(kFalloffBits), kFalloffBits, 0, 1);
  p.im.w_health = unit_map(in.take(kWeightBits), kWeightBits, 0, 1);
  p.im.w_cooldown = unit_map(in.take(kWeightBits), kWeightBits, 0, 1);
  p.im.w_const = unit_map(in.take(kConstBits), kConstBits, 0, 8);
  p.target = TargetRule::kInfluenceMap;
  return p;
}

Chromosome encode(const ControllerParams& params) {
  Chromosome c{};
  BitWriter out(c);
  for (const auto& f : params.fields) {
    out.put(nearest_code(f.c, kCoefficientBits, -kMaxCoefficient, kMaxCoefficient),
            kCoefficientBits);
    // The nearest integer exponent (chromosomes hold only integers).
    const double e = std::clamp(f.e, double{kMinExponent}, double{kMaxExponent});
    out.put(static_cast<unsigned>(std::lround(e) - kMinExponent), kExponentBits);
  }
  // The radius code whose decoding is nearest (ties to the smaller code).
  unsigned best = 0;
  for (unsigned code = 0; code <= max_code(kRadiusBits); ++code) {
    if (std::abs(radius_of_code(code) - params.im.radius) <
        std::abs(radius_of_code(best) - params.im.radius))
      best = code;
  }
  out.put(best, kRadiusBits);
  out.put(nearest_code(params.im.falloff, kFalloffBits, 0, 1), kFalloffBits);
  out.put(nearest_code(params.im.w_health, kWeightBits, 0, 1), kWeightBits);
  out.put(nearest_code(params.im.w_cooldown, kWeightBits, 0, 1), kWeightBits);
  out.put(nearest_code(params.im.w_const, kConstBits, 0, 8), kConstBits);
  return c;
}

int chromosome_bits(int type_count) {
  return kChromosomeBits * type_count;
}

std::vector<std::uint8_t> parse_chromosome_blocks(std::string_view text) {
  if (text.empty() || text.size() % kChromosomeBits != 0) {
    throw InputError("chromosome: expected a multiple of " + std::to_string(kChromosomeBits) +
                     " characters of 0/1 (one block per unit type), got " +
                     std::to_string(text.size()));
  }
  std::vector<std::uint8_t> bits(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '0' && text[i] != '1') {
      throw InputError("chromosome: character " + std::to_string(i + 1) + " is not 0 or 1");
    }
    bits[i] = static_cast<std::uint8_t>(text[i] - '0');
  }
  return bits;
}

std::string bits_to_string(std::span<const std::uint8_t> bits) {
  std::string s(bits.size(), '0');
  for (std::size_t i = 0; i < bits.size(); ++i) s[i] = bits[i] ? '1' : '0';
  return s;
}

SideController decode_side(std::span<const std::uint8_t> bits, std::span<const int> composition,
                           const ChromosomeReading& reading) {
  const int blocks = composition.empty() ? 1 : static_cast<int>(composition.size());
  if (static_cast<int>(bits.size()) != chromosome_bits(blocks)) {
    throw InputError("chromosome: " + std::to_string(bits.size()) + " bits for a side of " +
                     std::to_string(blocks) + " unit type(s); expected " +
                     std::to_string(chromosome_bits(blocks)));
  }
  SideController side;
  for (int k = 0; k < blocks; ++k) {
    Chromosome c{};
    std::copy_n(bits.begin() + k * kChromosomeBits, kChromosomeBits, c.begin());
    side.blocks.push_back({composition.empty() ? kEveryType : composition[k], decode(c, reading)});
  }
  return side;
}

int SideController::block_index(int unit_type) const {
  int every = -1;
  for (int k = 0; k < static_cast<int>(blocks.size()); ++k) {
    if (blocks[k].unit_type == unit_type) return k;
    if (blocks[k].unit_type == kEveryType && every < 0) every = k;
  }
  return every;
}

std::string_view target_rule_name(TargetRule rule) {
  return rule == TargetRule::kInfluenceMap ? "influence-map" : "nearest-enemy";
}

}  // namespace micro3d
