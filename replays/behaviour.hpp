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
  double shots_moving_away = 0;  // shots fired while moving away from the target
  // shots fired while moving across the line to the target: more speed
  // across it than along it, and not slower than the moving-away threshold
  double shots_moving_across = 0;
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
  double spread = 0;        // that mean spread itself (RMS distance from the centroid)
  // mean over the same frames of the RMS altitude about the side's mean
  double altitude_spread = 0;
  // Turning and climbing, over unit-ticks alive in two consecutive frames
  // (with a living enemy in the second): the paper's "tight circling on a
  // plane" and units that "change altitude more frequently".
  int turn_samples = 0;         // of those, moving horizontally in both at >= a tenth of top speed
  double turn_rate = 0;         // mean |change of horizontal heading| per second (rad/s)
  double tight_turn_share = 0;  // turn samples on a circle of radius below the unit's weapon range
  double climb_reversals = 0;   // vertical velocity changing sign, per unit-minute
  std::vector<std::string> labels;  // every label whose thresholds are met, in priority order
  std::string label;                // the first of `labels`, or "none"
};

// One unit type of a side: the side's metrics computed over that type's
// units alone (docs/BEHAVIOUR.md, "Sides of several types"): its own
// unit-ticks, shots, spread and surround (attackers of that type only),
// against every living unit of the other side.
struct TypeBehaviour {
  int type = 0;  // index into Metadata::types
  SideBehaviour behaviour;
};

struct Behaviour {
  std::array<SideBehaviour, kSides> sides;
  // Per side, one entry per unit type the side has, in the metadata's type
  // order. A side of one type has one entry equal to `sides[side]`.
  std::array<std::vector<TypeBehaviour>, kSides> types;
};

Behaviour analyse_behaviour(const Replay& replay);

// What a viewer is told of a side's behaviour: its label, or for a side of
// several types each type's, "FVulture kiting, FZealot none" (the
// renderer's HUD pill, tile labels and reel captions).
std::string behaviour_text(const Behaviour& behaviour, const Metadata& meta, int side);

}  // namespace micro3d::replay
