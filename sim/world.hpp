#pragma once
// The static description of the arena and the clock (configs/world.yaml).
#include <Eigen/Core>

namespace micro3d {

// How weapons are used, beyond each type's numbers (docs/MODEL.md, "Weapons").
struct WeaponRules {
  // When a cooldown elapses: on every tick (StarCraft), or only on ticks the
  // unit's nearest enemy is within range (the authors' FastEcslent, where a
  // unit must stay engaged for a whole cooldown before each attack).
  enum class CooldownClock { kAlways, kWhileEngaged };
  CooldownClock cooldown_clock = CooldownClock::kAlways;
  bool start_loaded = false;  // false: ready at tick 0; true: a full cooldown to wait
  bool stop_to_fire = false;  // an attack leaves the shooter at speed 0 (FastEcslent)
  // Whom a weapon fires at: the nearest living enemy now (the paper's words),
  // or the closest enemy ever seen (FastEcslent's DistanceMgr never resets
  // its record, so a unit keeps firing at the record holder, dead or alive,
  // until a living enemy comes closer than the record).
  enum class Targeting { kNearest, kClosestEver };
  Targeting targeting = Targeting::kNearest;
  // After an attack: the remaining cooldown grows by the weapon's cooldown,
  // carrying the part of a tick by which the weapon was late (mean period
  // the cooldown itself), or is set to the full cooldown (FastEcslent's
  // unitWeapons.cpp: a whole number of ticks, ceil(cooldown / dt)).
  enum class CooldownReset { kCarry, kRestart };
  CooldownReset cooldown_reset = CooldownReset::kCarry;
};

// How units steer (docs/MODEL.md, "Movement").
struct MotionRules {
  // Desired speed: the paper's max_speed (1 + cos theta) / 2, or always the
  // top speed (FastEcslent: Micro::init sets desired speed to max every tick
  // and physics3D1 multiplies the speed by 3 each tick, clamped).
  enum class SpeedLaw { kDesiredSpeed, kTopSpeed };
  SpeedLaw speed_law = SpeedLaw::kDesiredSpeed;
  // Top speed only: speed <- min(max_speed, regain (s + step toward
  // max_speed / regain)); 1 is plain acceleration, FastEcslent's is 3.
  double speed_regain = 1;
  // Heading: turn by at most turn_rate dt per tick, or by the fraction
  // turn_rate dt of the remaining angle (FastEcslent's Slerp).
  enum class TurnLaw { kRate, kSlerp };
  TurnLaw turn_law = TurnLaw::kRate;
  // Altitude: part of a 3D heading with the vertical speed bounded by the
  // climb rate, or a horizontal heading and an altitude that moves at the
  // climb rate toward z + altitude_gain n F_z (FastEcslent's physics3D1 and
  // micro.cpp: n = 1 + the living others, which scale F there).
  enum class VerticalLaw { kHeading, kAltitudeTarget };
  VerticalLaw vertical_law = VerticalLaw::kHeading;
  double altitude_gain = 0;
  // The altitude-target law's aim is clamped to [altitude_aim_floor, max z]
  // (FastEcslent's micro.cpp clamps the desired altitude to [2, max]).
  double altitude_aim_floor = 0;
  // After each move the altitude is clamped to the world box, or not
  // (FastEcslent's physics3D1.cpp computes that clamp and discards it: a
  // unit placed below ground climbs back at the climb rate). x and y stay
  // clamped to the box either way.
  enum class AltitudeClamp { kBox, kNone };
  AltitudeClamp altitude_clamp = AltitudeClamp::kBox;
  // Within arrival_radius of an influence-map target a unit's desired
  // heading and altitude stop following the field (FastEcslent's
  // Micro::done(), within sqrt(2) turning radii): it coasts past.
  enum class Arrival { kNone, kCoast };
  Arrival arrival = Arrival::kNone;
  double arrival_radius = 0;

  bool is_paper_default() const {
    return speed_law == SpeedLaw::kDesiredSpeed && turn_law == TurnLaw::kRate &&
           vertical_law == VerticalLaw::kHeading && altitude_clamp == AltitudeClamp::kBox;
  }
};

// The target field's law (docs/MODEL.md, "Potential fields"): c x^e toward
// the target with the bounded base x = 1 + d / 1000, or FastEcslent's
// micro.cpp: c / x^e with x = d + 1, directed from the target to the unit.
enum class TargetLaw { kBounded, kFastEcslent };

// The sign of an influence-map target's field: the gene's (a negative c_13
// repels, as FastEcslent's micro.cpp applies it), or always toward the
// target with strength |c_13| (the paper's "a single attractive potential
// field exerted by the target location", "exerts a purely attractive
// potential field").
enum class TargetSign { kGene, kAttract };

// Whose parameters build the map a side's target comes from: its own over
// its enemies (the paper's words), or, as FastEcslent's InfluenceMap does,
// each unit adds to its own side's map with its own parameters and a side
// targets the lowest cell of the other side's map.
enum class InfluenceOwnership { kEnemyMap, kOwnMap };

// When the influence-map target is first picked: at tick 0 (then every
// interval), or only after one interval (FastEcslent's InfluenceMap::tick,
// whose lowest cell starts at the map's first cell): until then every
// influence-map target is `initial_target`.
enum class FirstRebuild { kStart, kAfterInterval };

// Ties for the lowest cell: the cell nearest the side's centroid, then the
// lowest linear index; or the first strictly lower cell in FastEcslent's
// setMinMax scan (source by source in unit order, each source's cube by x,
// then altitude, then y).
enum class TieBreak { kCentroid, kEntityOrder };

// How a 226-bit chromosome is read (docs/MODEL.md, "Chromosome"): the
// paper's reading (most significant bit first, top code at the top of each
// range, integer exponents, influence-map bits 4+4+3+3+4), or FastEcslent's
// extractParametersFromChromosome (least significant bit first, code k of n
// bits onto min + k (max - min) / 2^n, bits 3+3+4+4+4, fields c / x^e).
enum class ChromosomeDecoder { kPaper, kFastEcslent };

struct WorldSpec {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // lower corner; z is altitude
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  // upper corner
  double dt = 0;                                  // seconds per tick
  int tick_limit = 0;                             // a skirmish is a draw after this many ticks
  double im_cell_size = 0;                        // edge of an influence-map cell
  int im_rebuild_interval = 0;                    // ticks between influence-map rebuilds
  InfluenceOwnership im_ownership = InfluenceOwnership::kEnemyMap;
  FirstRebuild im_first_rebuild = FirstRebuild::kStart;
  Eigen::Vector3d im_initial_target = Eigen::Vector3d::Zero();  // after-interval only
  TieBreak im_tie_break = TieBreak::kCentroid;
  TargetLaw target_law = TargetLaw::kBounded;
  TargetSign target_sign = TargetSign::kGene;
  ChromosomeDecoder chromosome_decoder = ChromosomeDecoder::kPaper;

  WeaponRules weapons;
  MotionRules motion;
};

}  // namespace micro3d
