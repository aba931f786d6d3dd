#include "experiment/video_choice.hpp"

#include <algorithm>

#include "replays/member_role.hpp"

namespace micro3d {
namespace {

// "member 69, most survival, vulture-cloud": its role in words
// (replays/member_role.hpp), none for a member chosen by its id.
std::string what(const ReplayFacts& r) {
  const std::string words = replay::role_words(r.role);
  return "member " + std::to_string(r.member) + ", " + (words.empty() ? "" : words + ", ") +
         r.scenario_label;
}

}  // namespace

std::vector<VideoChoice> member_videos(const std::string& group,
                                       const std::vector<ReplayFacts>& replays) {
  std::vector<VideoChoice> out;
  for (std::size_t k = 0; k < replays.size();) {
    std::size_t end = k, best = k;
    while (end < replays.size() && replays[end].member == replays[k].member &&
           replays[end].role == replays[k].role) {
      if (replays[end].action > replays[best].action) best = end;
      ++end;
    }
    const ReplayFacts& r = replays[best];
    const std::string stem = group + "-" + r.role + "-" + r.scenario_label;
    out.push_back({r.file, stem + ".mp4", stem + "-paths.svg", what(r)});
    k = end;
  }
  return out;
}

CompareChoice compare_choice(const std::vector<ReplayFacts>& replays) {
  std::vector<std::string> labels;
  for (const auto& r : replays)
    if (std::find(labels.begin(), labels.end(), r.scenario_label) == labels.end())
      labels.push_back(r.scenario_label);
  CompareChoice choice;
  double best = -1;
  for (const auto& label : labels) {
    double sum = 0;
    for (const auto& r : replays)
      if (r.scenario_label == label) sum += r.action;
    if (sum > best) best = sum, choice.scenario_label = label;
  }
  for (const auto& r : replays)
    if (r.scenario_label == choice.scenario_label) choice.replays.push_back(r.file);
  return choice;
}

}  // namespace micro3d
