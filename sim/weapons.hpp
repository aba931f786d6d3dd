#pragma once
// Weapons: a ready unit attacks the nearest living enemy within range, in any
// direction. Attacks of one tick are simultaneous: targets are chosen from the
// state at the start of the tick, so a unit killed this tick still fires.
#include <vector>

#include "sim/skirmish_state.hpp"
#include "sim/world.hpp"

namespace micro3d {

struct WeaponSpec {
  double range2 = 0;  // squared range
  double cooldown = 0;
  double damage_per_hit = 0;
  int hits = 1;
  double armor = 0;  // this unit's, taken off each hit it receives
};

// A weapon is ready when its remaining cooldown is at most this; absorbs the
// rounding of repeatedly subtracting dt (1.1 s is 11 ticks, not 10.99..).
inline constexpr double kReadyEpsilon = 1e-9;

// Counts cooldowns down by dt (only for units whose nearest enemy is in range
// with the engaged clock), fires every ready weapon whose nearest enemy
// (index nearest[i], squared distance nearest_d2[i]; -1 for none) is in range,
// appends ShotEvents and DeathEvents, and marks the killed units dead.
void fire_weapons(SkirmishState& s, const std::vector<WeaponSpec>& weapons,
                  const std::vector<int>& nearest, const std::vector<double>& nearest_d2, double dt,
                  const WeaponRules& rules);

}  // namespace micro3d
