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
    for (const Behaviour& b : behaviours) ++s.labels[b.sides[side].label];
    for (const SummaryMetric& m : kSummaryMetrics) {
      std::vector<double> values;
      for (const Behaviour& b : behaviours) values.push_back(b.sides[side].*m.of);
      s.*m.median = median(std::move(values));
    }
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
