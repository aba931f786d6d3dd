#pragma once
// The 13 potential fields, F = T + D + H + W, each of the form c x^e with the
// bounded bases of the authors' engine: x = 1 + d/1000 for distances, 1 + h for
// health and 1 + w for cooldown fractions (docs/MODEL.md).
//
// The pair loops are the simulator's hot spot, designed as follows:
// - each side's living units are gathered into a padded structure-of-arrays
//   block once per tick;
// - the health and cooldown terms of a unit depend only on that unit and on
//   the viewer's side, so they are evaluated once per unit per tick
//   (friend_terms, enemy_terms), never per pair;
// - every pair is visited once: its distance, bases and reciprocals serve
//   both units (the two directions differ only in the law and the other's
//   terms);
// - eight pairs at a time run in vector registers, and running sums are kept
//   in four lanes with a fixed order of additions, so results do not depend
//   on the instruction set or the vector width.
#include <cmath>
#include <vector>

#include "sim/controller.hpp"
#include "sim/world.hpp"

namespace micro3d {

inline constexpr int kLanes = 4;
// Entries of padding after a block's units: the pair loops read eight at a time.
inline constexpr int kBlockPadding = 2 * kLanes;

// x^e for the paper's integer exponents (-7..8) by repeated squaring; x > 0
// and inv_x == 1 / x. Only exact operations on the chosen powers, so the lane
// version in potential_fields.cpp gives the same bits.
inline double integer_power(double x, double inv_x, int e) {
  const double b = e < 0 ? inv_x : x;
  const unsigned k = static_cast<unsigned>(e < 0 ? -e : e);
  const double b2 = b * b, b4 = b2 * b2;
  double r = (k & 1u) ? b : 1.0;
  if (k & 2u) r *= b2;
  if (k & 4u) r *= b4;
  if (k & 8u) r *= b4 * b4;
  return r;
}

// x^e: repeated squaring for integer e (all that chromosomes give), else
// std::pow. The lane version calls the same functions, so the same bits.
inline double field_power(double x, double inv_x, double e) {
  const int k = static_cast<int>(e);
  if (k == e) return integer_power(x, inv_x, k);
  return std::pow(x, e);
}

// c x^e with the bounded distance base x = 1 + distance / 1000.
inline double distance_law(const FieldParam& f, double distance) {
  const double x = 1.0 + distance * 1e-3;
  return f.c * field_power(x, 1.0 / x, f.e);
}

// std::pow(x, e), bit for bit, remembered in a small per-thread table: for
// bases that repeat (the ratio laws' 1 + h and 1 + w), where a fractional
// exponent would otherwise cost a std::pow per unit per tick.
double repeated_pow(double x, double e);

// The H and W magnitudes one unit with health fraction h and cooldown
// fraction w exerts on a viewer whose controller is `p`.
double friend_terms(const ControllerParams& p, double h, double w);
double enemy_terms(const ControllerParams& p, double h, double w);

// Two distance laws felt from every other unit of one kind: attract - repel.
struct PairLaw {
  FieldParam attract, repel;
};

// The living units of one side for one tick, padded with inert entries
// (mask 0) so that any run of kBlockPadding entries starting before `count`
// exists.
struct FieldBlock {
  int count = 0;
  std::vector<double> x, y, z;
  std::vector<double> friend_terms;      // H + W felt by a friend of the block's own controller
  std::vector<double> health, cooldown;  // the unit's fractions, inputs of the terms
  std::vector<double> mask;              // 1 for a unit, 0 for padding
  std::vector<int> unit;                 // unit index of each entry, -1 for padding
  // Outputs: D + H + W on each entry, and its nearest enemy (entry index in
  // the other block, -1 if none) with the squared distance.
  std::vector<double> fx, fy, fz;
  // The point each entry's target field pulls toward; target_on 0: none.
  std::vector<double> target_x, target_y, target_z, target_on;
  std::vector<double> nearest_d2;
  std::vector<double> nearest;  // held as double so lanes can select it

  // Sizes every array for `capacity` units (and the padding); push grows
  // them when a block was not reserved.
  void reserve(int capacity);
  void clear();
  // A living unit with its health and remaining-cooldown fractions.
  void push(int unit_index, double px, double py, double pz, double health_fraction,
            double cooldown_fraction);
  // Pads the block, evaluates every entry's friend terms (four at a time,
  // the same bits as friend_terms()) and zeroes the outputs; call after the
  // last push. `own` is the block's controller.
  void seal(const ControllerParams& own);
};

// Who feels a block's H + W terms: a unit of the same side or of the other.
enum class Relation { kFriend, kEnemy };

// The H + W terms each entry of the sealed block `source` exerts on a viewer
// steered by `viewer` (four at a time, the same bits as friend_terms() and
// enemy_terms()); `out` gets one value per entry and zeros for the padding.
void felt_terms(const FieldBlock& source, const ControllerParams& viewer, Relation relation,
                std::vector<double>& out);

// Adds the friend fields between every pair of entries of `block`.
void accumulate_friend_pairs(FieldBlock& block, const PairLaw& law);

// Adds the fields between every entry of `a` and every entry of `b`: a's
// units feel `law_a` and b's terms as a's controller weighs them
// (`b_felt_by_a`, from felt_terms), b's units feel `law_b` and
// `a_felt_by_b`. Blocks of two sides are enemies: each entry's nearest entry
// of the other block is found too (ties go to the lowest index; the results
// replace what `nearest` held). Blocks of one side that follow different
// parameter blocks (a mixed side) are friends.
void accumulate_enemy_pairs(FieldBlock& a, FieldBlock& b, const PairLaw& law_a,
                            const PairLaw& law_b, const std::vector<double>& b_felt_by_a,
                            const std::vector<double>& a_felt_by_b);
void accumulate_friend_pairs_between(FieldBlock& a, FieldBlock& b, const PairLaw& law_a,
                                     const PairLaw& law_b, const std::vector<double>& b_felt_by_a,
                                     const std::vector<double>& a_felt_by_b);

// F = T + (D + H + W): adds the target field toward each entry's target
// point in front of the sums already in (fx, fy, fz), four entries at a time
// (an entry at its target, or without one, gets T = 0). The law: c x^e
// toward the target with x = 1 + d / 1000 (kBounded), or FastEcslent's
// c / x^e with x = d + 1 along the direction from the target to the unit.
// Under TargetSign::kAttract the field points toward the target with |c|.
void add_target_field(FieldBlock& block, const FieldParam& target, TargetLaw law,
                      TargetSign sign = TargetSign::kGene);

}  // namespace micro3d
