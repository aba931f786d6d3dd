#include "micro/front_selection.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "base/input_error.hpp"

namespace micro3d {
namespace {

// Damage done ascending, then survival descending, then id: the order the
// front is drawn in, from the top left to the bottom right.
bool front_order(const Individual* a, const Individual* b) {
  if (a->objectives[0] != b->objectives[0]) return a->objectives[0] < b->objectives[0];
  if (a->objectives[1] != b->objectives[1]) return a->objectives[1] > b->objectives[1];
  return a->id < b->id;
}

}  // namespace

std::vector<ChosenMember> choose_members(const std::vector<Individual>& front,
                                         const std::vector<std::string>& tokens) {
  if (front.empty()) throw InputError("the front is empty");
  std::vector<const Individual*> sorted;
  for (const auto& ind : front) {
    if (ind.objectives.size() != 2)
      throw InputError("choosing front members needs exactly two objectives");
    sorted.push_back(&ind);
  }
  std::sort(sorted.begin(), sorted.end(), front_order);
  const int n = static_cast<int>(sorted.size());
  // The extremes: most damage done is the last in front order, most survival
  // the first among those with the highest survival.
  int most_damage = n - 1, most_survival = 0;
  for (int k = 0; k < n; ++k)
    if (sorted[k]->objectives[1] > sorted[most_survival]->objectives[1]) most_survival = k;
  int knee = -1;
  {
    const double x0 = sorted[most_survival]->objectives[0],
                 y0 = sorted[most_survival]->objectives[1];
    const double x1 = sorted[most_damage]->objectives[0], y1 = sorted[most_damage]->objectives[1];
    const double len = std::hypot(x1 - x0, y1 - y0);
    double best = 0;
    for (int k = 0; k < n && len > 0; ++k) {
      const double x = sorted[k]->objectives[0], y = sorted[k]->objectives[1];
      const double d = std::fabs((x1 - x0) * (y0 - y) - (x0 - x) * (y1 - y0)) / len;
      if (d > best) best = d, knee = k;
    }
  }

  std::vector<std::string> roles(n);
  auto add = [&](int k, const std::string& role) {
    if (roles[k].find(role) != std::string::npos) return;
    roles[k] += (roles[k].empty() ? "" : "+") + role;
  };
  for (const std::string& t : tokens) {
    if (t == "extremes") {
      add(most_survival, "most-survival");
      add(most_damage, "most-damage-done");
    } else if (t == "knee") {
      if (knee >= 0) add(knee, "knee");
    } else if (t == "all") {
      for (int k = 0; k < n; ++k) {
        if (k == most_survival) add(k, "most-survival");
        if (k == most_damage) add(k, "most-damage-done");
        if (k == knee) add(k, "knee");
        if (roles[k].empty()) add(k, "member");
      }
    } else {
      std::uint64_t id = 0;
      const auto r = std::from_chars(t.data(), t.data() + t.size(), id);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size())
        throw InputError("--members: '" + t + "' is not extremes, knee, all or a member id");
      int found = -1;
      for (int k = 0; k < n; ++k)
        if (sorted[k]->id == id) found = k;
      if (found < 0) throw InputError("--members: the front has no member with id " + t);
      if (roles[found].empty()) add(found, "member");
    }
  }
  std::vector<ChosenMember> chosen;
  for (int k = 0; k < n; ++k)
    if (!roles[k].empty()) chosen.push_back({sorted[k], roles[k], k});
  return chosen;
}

}  // namespace micro3d
