#pragma once
// Everything about a skirmish that does not change while it runs (MuJoCo's
// "model"): the world, the unit types and each side's controller.
#include <array>

#include "sim/controller.hpp"
#include "sim/scenario.hpp"
#include "sim/unit_type.hpp"
#include "sim/world.hpp"

namespace micro3d {

struct SkirmishModel {
  WorldSpec world;
  UnitCatalog types;
  std::array<SideController, kSideCount> controllers{};
};

}  // namespace micro3d
