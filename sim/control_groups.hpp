#pragma once
// A side's units split by the parameter block that steers them (docs/MODEL.md,
// "Mixed sides"). The paper's sides have one group each; a side of several
// unit types with a block per type has a group per type. Groups are ordered
// side 0 first, each side's in the order of its controller's blocks, and
// every per-tick stage (influence maps, fields, targets) works group by group.
#include <vector>

#include <Eigen/Core>

#include "sim/potential_fields.hpp"
#include "sim/skirmish_model.hpp"
#include "sim/skirmish_state.hpp"

namespace micro3d {

struct ControlGroup {
  int side = 0;
  const ControllerParams* params = nullptr;  // the block, owned by the model
  std::vector<int> members;                  // unit indices, ascending
  FieldBlock block;                          // the living members, this tick
  // The influence-map target (target rule kInfluenceMap), as last rebuilt.
  int im_cell = -1;
  Eigen::Vector3d im_target = Eigen::Vector3d::Zero();
  // Whether im_target holds a point: a cell's centre, or world.yaml's
  // initial_target before the first rebuild (first_rebuild: after-interval).
  bool im_on = false;
};

// The groups of a skirmish's units (state.side and state.type set). Throws
// InputError when a unit's type has no block on its side.
std::vector<ControlGroup> make_control_groups(const SkirmishModel& model,
                                              const SkirmishState& state);

}  // namespace micro3d
