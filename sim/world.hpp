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
};

struct WorldSpec {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // lower corner; z is altitude
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  // upper corner
  double dt = 0;                                  // seconds per tick
  int tick_limit = 0;                             // a skirmish is a draw after this many ticks
  double im_cell_size = 0;                        // edge of an influence-map cell
  int im_rebuild_interval = 0;                    // ticks between influence-map rebuilds

  WeaponRules weapons;
};

}  // namespace micro3d
