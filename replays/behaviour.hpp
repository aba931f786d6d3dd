#pragma once
// Behaviour metrics of each side, computed from a replay alone, and the
// label derived from them (docs/BEHAVIOUR.md gives every definition and
// threshold): the paper's kiting, fleeing, englobing and dispersing.
#include <array>
#include <string>
#include <vector>

#include "replays/replay.hpp"

namespace micro3d::replay {

// Shares are in [0, 1] and means are 0 when their sample is empty, so no
// field is ever NaN. "Unit-ticks" are pairs (frame, living unit of the side)
// in frames where the other side has a living unit: the sample of every
// per-unit-tick metric.
struct SideBehaviour {
  int units = 0;       // units of the side in the metadata
  int unit_ticks = 0;  // alive unit-ticks with a living enemy
  int shots = 0;       // attacks the side made
  // shots / the attacks its weapons could have made over its unit-ticks
  // (1: firing whenever the weapon is ready)
  double fire_rate = 0;
  // unit-ticks with an enemy inside own range or the unit inside an enemy's range
  double contact_share = 0;
  // of the contact unit-ticks: an enemy inside own range and no enemy with the unit in its range
  double outranging_share = 0;
  double shots_moving_away = 0;         // shots fired while moving away from the target
  double nearest_over_own_range = 0;    // mean distance to the nearest enemy / own weapon range
  double nearest_over_enemy_range = 0;  // ... / that enemy's weapon range
  // unit-ticks moving away from the nearest enemy with no enemy inside own range
  double retreat_share = 0;
  int surround_samples = 0;  // (frame, enemy) pairs inside the range of >= 2 of the side's units
  double surround = 0;      // mean 1 - |mean direction victim -> attacker|: 0 one-sided, 1 balanced
  double surround_3d = 0;   // mean 3 x smallest eigenvalue of those directions' second moment:
                            // 0 all in one plane with the victim, 1 as even as a sphere
  double spread_start = 0;  // RMS distance of the units from their centroid in frame 0
  double spread_ratio = 0;  // mean spread over frames with >= 2 living units / spread_start
  std::vector<std::string> labels;  // every label whose thresholds are met, in priority order
  std::string label;                // the first of `labels`, or "none"
};

struct Behaviour {
  std::array<SideBehaviour, kSides> sides;
};

Behaviour analyse_behaviour(const Replay& replay);

}  // namespace micro3d::replay
