#pragma once
// Which videos of an experiment directory show which replays, as the
// gallery needs to know (a member's own video, the comparisons it is in,
// the reel). The paper experiment's videos are chosen by the same pure
// functions its video stages use (experiment/video_choice.hpp), so the two
// cannot disagree; the co-evolution experiment's are its three fixed files
// (experiment/coevolution_videos.hpp) and, for each arms-race replay, a clip
// of its own that the gallery stage renders (the reel alone would give every
// champion the same video).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "experiment/experiment_identity.hpp"
#include "experiment/video_choice.hpp"

namespace micro3d {

// From DIR/experiment.json, or in a directory from before it, the files
// present: fronts/Plast.csv (paper) or runs/coevolution-seed-01
// (co-evolution). Throws InputError naming `dir`.
ExperimentKind experiment_kind(const std::filesystem::path& dir);

struct VideoSpec {
  enum Kind { kMember, kComparison, kReel };
  std::string file;                  // relative to DIR: "videos/compare-plast.mp4"
  std::vector<std::string> replays;  // relative to DIR/replays: "vultures/knee_....m3r"
  std::string caption;
  Kind kind = kMember;
  bool gallery_renders = false;  // a clip the gallery stage renders itself
  std::string figure = "";  // a member video's path figure, relative to DIR: "videos/...-paths.svg"
};

// The clip of an arms-race replay ("arms-race/gen-003_....m3r", relative
// to DIR/replays), relative to DIR: "videos/arms-race/gen-003_....mp4".
std::string arms_race_clip(const std::string& replay_file);
// Its path figure: "videos/arms-race/gen-003_....-paths.svg".
std::string arms_race_figure(const std::string& replay_file);

// Every video the experiment renders, whether or not it exists (yet), in
// the order the page lists them. `groups`: each replay group's facts
// (ReplayFacts::file relative to DIR/replays), by group name.
std::vector<VideoSpec> experiment_videos(
    ExperimentKind kind, const std::map<std::string, std::vector<ReplayFacts>>& groups,
    const std::vector<std::string>& reel_replays);

}  // namespace micro3d
