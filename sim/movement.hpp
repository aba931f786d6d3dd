#pragma once
// RTS-style steering, by the laws of world.motion (docs/MODEL.md, "Movement"):
// - the paper's words (the default): the heading turns toward the desired
//   direction at a bounded rate, speed follows max_speed (1 + cos theta) / 2
//   at a bounded acceleration, and the vertical rate is bounded by the climb
//   rate; these run four units at a time (steer_and_move_all);
// - FastEcslent's laws, each chosen alone: top speed always (with its
//   geometric regain after a stop), a Slerp turn (a fraction of the remaining
//   angle), a horizontal heading with an altitude that climbs toward a target
//   at the climb rate. The altitude law with the paper's speed and rate turn
//   (configs/, the default) runs on lanes too; the other combinations through
//   the scalar steer_and_move.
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

// Moves unit i one tick of `dt` seconds along the desired direction
// (fx, fy, fz); a zero vector keeps the heading and asks for speed 0.
void steer_and_move(SkirmishState& s, int i, const MotionLimits& limits, double fx, double fy,
                    double fz, const WorldSpec& world);

// Every unit's limits, as structure of arrays, and what the lanes derive
// from them once: the rate law's turn angle atan2(sin_turn, cos_turn) (the
// angle steer_and_move turns by under altitude-target) and its cosine and sine.
struct MotionTable {
  std::vector<double> max_speed, speed_step, cos_turn, sin_turn, climb_rate, turn_fraction;
  std::vector<double> rate_angle, cos_rate_angle, sin_rate_angle;
  void assign(const std::vector<MotionLimits>& limits);
  MotionLimits at(int i) const;
};

// Moves every living unit along (fx[i], fy[i], fz[i]), four or eight at a
// time where the laws have a lane version, with exactly the arithmetic of
// steer_and_move (so the same bits); dead units stay where they are with
// zero velocity and speed.
void steer_and_move_all(SkirmishState& s, const MotionTable& limits, const std::vector<double>& fx,
                        const std::vector<double>& fy, const std::vector<double>& fz,
                        const WorldSpec& world);

}  // namespace micro3d
