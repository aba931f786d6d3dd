#include "replays/behaviour_summary.hpp"

#include <algorithm>

#include "replays/replay_reader.hpp"

namespace micro3d::replay {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

}  // namespace

std::array<SideSummary, kSides> summarise_behaviour(const std::vector<Behaviour>& behaviours) {
  std::array<SideSummary, kSides> out;
  for (int side = 0; side < kSides; ++side) {
    SideSummary& s = out[side];
    s.replays = static_cast<int>(behaviours.size());
    std::vector<double> turn, tight, climb, spread, altitude;
    for (const Behaviour& b : behaviours) {
      const SideBehaviour& x = b.sides[side];
      ++s.labels[x.label];
      turn.push_back(x.turn_rate), tight.push_back(x.tight_turn_share);
      climb.push_back(x.climb_reversals), spread.push_back(x.spread);
      altitude.push_back(x.altitude_spread);
    }
    s.turn_rate = median(std::move(turn));
    s.tight_turn_share = median(std::move(tight));
    s.climb_reversals = median(std::move(climb));
    s.spread = median(std::move(spread));
    s.altitude_spread = median(std::move(altitude));
  }
  return out;
}

std::array<SideSummary, kSides> summarise_replay_files(const std::vector<std::string>& files) {
  std::vector<Behaviour> behaviours;
  Metadata first;
  for (const std::string& f : files) {
    const Replay r = load_replay(f);
    if (behaviours.empty()) first = r.meta;
    behaviours.push_back(analyse_behaviour(r));
  }
  std::array<SideSummary, kSides> out = summarise_behaviour(behaviours);
  if (!behaviours.empty()) {
    for (int side = 0; side < kSides; ++side) {
      out[side].name = first.sides[side].name;
      out[side].composition = side_composition(first, side);
    }
  }
  return out;
}

std::string label_counts(const SideSummary& s) {
  std::vector<std::pair<std::string, int>> v(s.labels.begin(), s.labels.end());
  std::stable_sort(v.begin(), v.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string text;
  for (const auto& [label, n] : v)
    text += (text.empty() ? "" : ", ") + label + " " + std::to_string(n);
  return text.empty() ? "none" : text;
}

}  // namespace micro3d::replay
