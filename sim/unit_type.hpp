#pragma once
// The static description of a unit type (configs/units.yaml).
#include <string>
#include <vector>

namespace micro3d {

struct UnitType {
  std::string name;
  double max_hp = 0;           // hit points
  double max_speed = 0;        // units per second
  double acceleration = 0;     // units per second per second (speeding up and slowing down)
  double turn_rate = 0;        // radians per second
  double climb_rate = 0;       // bound on |vertical speed|, units per second
  double damage_per_hit = 0;   // hit points taken from the target per hit
  int hits_per_attack = 1;     // hits delivered by one attack (the zealot's 16 x 2)
  double weapon_range = 0;     // units, centre to centre
  double weapon_cooldown = 0;  // seconds between attacks
  double armor = 0;            // taken off each hit this unit receives (FastEcslent's ent.h)
};

using UnitCatalog = std::vector<UnitType>;

// Index of the type called `name`, or -1.
int find_unit_type(const UnitCatalog& catalog, const std::string& name);

}  // namespace micro3d
