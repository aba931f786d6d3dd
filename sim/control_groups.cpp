#include "sim/control_groups.hpp"

#include <string>

#include "base/input_error.hpp"

namespace micro3d {

std::vector<ControlGroup> make_control_groups(const SkirmishModel& model, const SkirmishState& s) {
  std::vector<ControlGroup> groups;
  for (int side = 0; side < kSideCount; ++side) {
    const SideController& controller = model.controllers[side];
    std::vector<std::vector<int>> members(controller.blocks.size());
    for (int i = s.side_begin[side]; i < s.side_end[side]; ++i) {
      const int block = controller.block_index(s.type[i]);
      if (block < 0) {
        throw InputError("side " + std::to_string(side) + " has no parameter block for unit type " +
                         model.types[s.type[i]].name);
      }
      members[block].push_back(i);
    }
    for (std::size_t b = 0; b < members.size(); ++b) {
      if (members[b].empty()) continue;
      ControlGroup g;
      g.side = side;
      g.params = &controller.blocks[b].params;
      g.members = std::move(members[b]);
      g.block.reserve(static_cast<int>(g.members.size()));
      groups.push_back(std::move(g));
    }
  }
  return groups;
}

}  // namespace micro3d
