#pragma once
// Shared fixtures: the project's real configs and small hand-built models.
#include <string>
#include <vector>

#include "loaders/sim_config.hpp"
#include "sim/skirmish.hpp"

namespace micro3d::test {

// configs/paper-words/ of the source tree (the paper's words throughout,
// the 3D-heading reading of the climb rate), loaded once: the unit tests'
// model, fixed whatever the shipped default reads.
const SimConfig& paper_config();
// configs/ of the source tree (the shipped default), loaded once.
const SimConfig& default_config();

// A controller with every field off.
ControllerParams zero_controller(TargetRule rule = TargetRule::kNearestEnemy);

// The paper's world and unit types with the given controllers.
SkirmishModel paper_model(const ControllerParams& player, const ControllerParams& opponent);

// A unit type that neither moves nor hurts: a target dummy.
UnitType dummy_type(double hp = 100);

UnitPlacement place(int side, int type, double x, double y, double z,
                    Eigen::Vector3d heading = Eigen::Vector3d::UnitX());

// Distance between units i and j.
double distance(const SkirmishState& s, int i, int j);

}  // namespace micro3d::test
