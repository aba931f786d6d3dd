#include "replays/member_role.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace micro3d::replay {
namespace {

struct RoleWords {
  std::string_view token, words;
};

// Front selection's tokens (micro/front_selection.cpp) in words.
constexpr std::array<RoleWords, 4> kRoleWords{{{"most-damage-done", "most damage"},
                                               {"most-survival", "most survival"},
                                               {"knee", "knee"},
                                               {"member", ""}}};

}  // namespace

std::string role_words(const std::string& role) {
  std::string out;
  for (std::size_t start = 0; start < role.size();) {
    const std::size_t plus = std::min(role.find('+', start), role.size());
    const std::string_view token = std::string_view(role).substr(start, plus - start);
    start = plus + 1;
    std::string_view words = token;
    for (const RoleWords& r : kRoleWords)
      if (r.token == token) words = r.words;
    if (words.empty()) continue;
    if (!out.empty()) out += ", ";
    out += words;
  }
  return out;
}

}  // namespace micro3d::replay
