#pragma once
// Behaviour metrics of each side, computed from a replay alone, and the
// label derived from them (docs/BEHAVIOUR.md gives every definition and
// threshold): the paper's kiting, fleeing, englobing and dispersing.
#include <array>
#include <string>
#include <vector>

#include "replays/replay.hpp"

namespace micro3d::replay {

struct SideBehaviour {
  int shots = 0;                 // attacks the side made
  double outranging_share = 0;   // alive unit-ticks with an enemy inside own range, outside its
  double shots_moving_away = 0;  // share of shots fired while moving away from the target
  double nearest_over_own_range = 0;    // mean distance to the nearest enemy / own weapon range
  double nearest_over_enemy_range = 0;  // ... / that enemy's weapon range
  double retreat_share = 0;  // alive unit-ticks moving away from the nearest enemy, not firing
  double surround = 0;       // how fully the side's attackers surround their victims, 0..1
  double spread_ratio = 0;   // mean spread of the side / its spread at the start
  std::vector<std::string> labels;  // every label whose thresholds are met, in priority order
  std::string label;                // the first of `labels`, or "none"
};

struct Behaviour {
  std::array<SideBehaviour, kSides> sides;
};

Behaviour analyse_behaviour(const Replay& replay);

}  // namespace micro3d::replay
