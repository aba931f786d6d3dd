#pragma once
// Which replays get a video: one per member, on the scenario with the most
// action, and the comparison of a group's members on the scenario where they
// do the most together. Pure functions of the replays' facts.
#include <cstdint>
#include <string>
#include <vector>

namespace micro3d {

// One replay of a group, in the group index's order (members in front
// order, then scenarios).
struct ReplayFacts {
  std::string file;  // relative to DIR/replays: "vultures/knee_id69_....m3r"
  std::string role, scenario_label;
  std::uint64_t member = 0;
  // How much happens: the damage both sides dealt, each as a share of the
  // other side's starting hp (the member's damage done + 1 - its survival).
  double action = 0;
};

struct VideoChoice {
  std::string replay;  // as ReplayFacts::file
  std::string video;   // file name in DIR/videos: GROUP-ROLE-SCENARIO.mp4
  std::string
      figure;  // its path figure (micro3d-render paths), beside it: GROUP-ROLE-SCENARIO-paths.svg
  std::string what;  // "member 69, most survival, vulture-cloud"
};

// For each member (a run of consecutive replays of one member and role) its
// replay with the most action, the first of equals.
std::vector<VideoChoice> member_videos(const std::string& group,
                                       const std::vector<ReplayFacts>& replays);

// The scenario whose replays have the most action summed over the members
// (the first of equals, in order of first appearance), and those replays.
struct CompareChoice {
  std::string scenario_label;
  std::vector<std::string> replays;
};
CompareChoice compare_choice(const std::vector<ReplayFacts>& replays);

}  // namespace micro3d
