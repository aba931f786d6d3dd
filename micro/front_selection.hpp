#pragma once
// Choosing members of a two-objective front (damage done, survival) by role:
// the extremes, the knee, every member, or ids.
#include <string>
#include <vector>

#include "nsga2/nsga2.hpp"

namespace micro3d {

struct ChosenMember {
  const Individual* member = nullptr;
  std::string role;     // "most-damage-done", "knee", "most-survival", "member"; joined by '+'
  int front_index = 0;  // position in the front sorted by damage done ascending
};

// `tokens`: each "extremes", "knee", "all" or a member id. Members come out
// once each, in front order. The knee is the member farthest from the line
// through the two extremes (none when the front has fewer than three
// distinct points). Throws InputError for an unknown token or id.
std::vector<ChosenMember> choose_members(const std::vector<Individual>& front,
                                         const std::vector<std::string>& tokens);

}  // namespace micro3d
