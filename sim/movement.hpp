#pragma once
// RTS-style steering, by the laws of world.motion (docs/MODEL.md, "Movement"):
// - the paper's words (the default): the heading turns toward the desired
//   direction at a bounded rate, speed follows max_speed (1 + cos theta) / 2
//   at a bounded acceleration, and the vertical rate is bounded by the climb
//   rate; these run four units at a time (steer_and_move_all);
// - FastEcslent's laws, each chosen alone: top speed always (with its
//   geometric regain after a stop), a Slerp turn (a fraction of the remaining
//   angle), a horizontal heading with an altitude that climbs toward a target
//   at the climb rate. Every combination of these laws runs on lanes too
//   (steer_general's arithmetic, so the same bits), whichever vertical law:
//   configs/, the default, FastEcslent's profiles and every fidelity cell.
#include <limits>
#include <vector>

#include "sim/skirmish_state.hpp"
#include "sim/world.hpp"

namespace micro3d {

struct MotionLimits {
  double max_speed = 0;
  double speed_step = 0;     // acceleration * dt
  double cos_turn = 1;       // cos(turn_rate * dt)
  double sin_turn = 0;       // sin(turn_rate * dt)
  double climb_rate = 0;     // units per second
  double turn_fraction = 0;  // turn_rate * dt: the Slerp law's share of the remaining angle
};

// What the rate law derives from a unit's limits once: its turn angle
// atan2(sin_turn, cos_turn), that angle's cosine and sine, and acos_floor, a
// cosine at or below which std::acos is certainly above that angle
// (-infinity when no such cosine was certified): below it a field is
// certainly beyond the turn limit, without calling acos.
struct RateTurn {
  double angle = 0, cos_angle = 1, sin_angle = 0;
  double acos_floor = -std::numeric_limits<double>::infinity();
};
RateTurn rate_turn_of(const MotionLimits& limits);

// What a given desired speed means: NaN is none (the law's own); any other
// value replaces the law's desired speed for that tick, clamped to
// [0, max_speed]. Under the desired-speed law the speed steps toward it at
// the acceleration; under top-speed it takes the top speed's place (the
// regain's aim and the cap), so a unit drops to it at once (that law has no
// braking but its cap) and regains up to it.
inline constexpr double kLawSpeed = std::numeric_limits<double>::quiet_NaN();

// The desired speed (units/s) the movement law derives for unit i from the
// desired direction (fx, fy, fz) and its heading now: max_speed (1 + cos
// theta) / 2 under desired-speed (0 for a zero or non-finite vector),
// max_speed under top-speed; the very value steer_and_move aims at, so that
// giving it back as a desired speed changes no bit.
double law_desired_speed(const SkirmishState& s, int i, double max_speed, double fx, double fy,
                         double fz, const WorldSpec& world);

// Moves unit i one tick of `dt` seconds along the desired direction
// (fx, fy, fz); a zero vector keeps the heading and asks for speed 0.
// `desired_speed` (kLawSpeed: none) replaces the law's, as above; the
// overload without it is the law's alone, compiled apart.
void steer_and_move(SkirmishState& s, int i, const MotionLimits& limits, double fx, double fy,
                    double fz, const WorldSpec& world);
void steer_and_move(SkirmishState& s, int i, const MotionLimits& limits, double fx, double fy,
                    double fz, const WorldSpec& world, double desired_speed);

// Every unit's limits, as structure of arrays, and their RateTurn (the
// angle steer_and_move turns by under the rate law), derived once.
struct MotionTable {
  std::vector<double> max_speed, speed_step, cos_turn, sin_turn, climb_rate, turn_fraction;
  std::vector<double> rate_angle, cos_rate_angle, sin_rate_angle, acos_floor;
  void assign(const std::vector<MotionLimits>& limits);
  MotionLimits at(int i) const;
  RateTurn rate_turn(int i) const;
};

// Moves every living unit along (fx[i], fy[i], fz[i]), four or eight at a
// time where the laws have a lane version, with exactly the arithmetic of
// steer_and_move (so the same bits); dead units stay where they are with
// zero velocity and speed. `desired_speed` (null: the law's for every unit)
// holds one desired speed per unit, NaN for the law's own. Null costs one
// test: the lanes that read it are compiled apart.
void steer_and_move_all(SkirmishState& s, const MotionTable& limits, const std::vector<double>& fx,
                        const std::vector<double>& fy, const std::vector<double>& fz,
                        const WorldSpec& world, const double* desired_speed = nullptr);

}  // namespace micro3d
