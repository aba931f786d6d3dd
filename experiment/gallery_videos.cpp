#include "experiment/gallery_videos.hpp"

#include "base/input_error.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

const std::vector<ReplayFacts>& group(const std::map<std::string, std::vector<ReplayFacts>>& groups,
                                      const std::string& name) {
  static const std::vector<ReplayFacts> none;
  const auto it = groups.find(name);
  return it == groups.end() ? none : it->second;
}

std::vector<std::string> files_of(const std::vector<ReplayFacts>& facts) {
  std::vector<std::string> files;
  for (const ReplayFacts& f : facts) files.push_back(f.file);
  return files;
}

// experiment/paper_videos.cpp's videos: one per member of each group, P_last
// compared, the reel.
std::vector<VideoSpec> paper_videos(const std::map<std::string, std::vector<ReplayFacts>>& groups,
                                    const std::vector<std::string>& reel_replays) {
  std::vector<VideoSpec> out;
  for (const char* g : {"vultures", "zealots"})
    for (const VideoChoice& v : member_videos(g, group(groups, g)))
      out.push_back({"videos/" + v.video,
                     {v.replay},
                     "its video: " + v.what,
                     VideoSpec::kMember,
                     false,
                     "videos/" + v.figure});
  const CompareChoice compare = compare_choice(group(groups, "vultures"));
  if (compare.replays.size() >= 2)
    out.push_back({"videos/compare-plast.mp4", compare.replays,
                   "P_last's members side by side on " + compare.scenario_label,
                   VideoSpec::kComparison});
  out.push_back({"videos/reel.mp4", reel_replays, "the reel: every member video's skirmish",
                 VideoSpec::kReel});
  return out;
}

// experiment/coevolution_videos.cpp's three, and a clip per arms-race replay.
std::vector<VideoSpec> coevolution_videos(
    const std::map<std::string, std::vector<ReplayFacts>>& groups) {
  std::vector<VideoSpec> out;
  for (const ReplayFacts& r : group(groups, "arms-race")) {
    out.push_back({arms_race_clip(r.file),
                   {r.file},
                   "its arms-race skirmish: " + r.role + ", " + r.scenario_label,
                   VideoSpec::kMember,
                   true,
                   arms_race_figure(r.file)});
  }
  out.push_back({"videos/compare-final.mp4", files_of(group(groups, "final")),
                 "the final champion against each opponent", VideoSpec::kComparison});
  out.push_back({"videos/compare-mixed.mp4", files_of(group(groups, "mixed-final")),
                 "mixed sides: the final champion against each opponent", VideoSpec::kComparison});
  out.push_back({"videos/arms-race.mp4", files_of(group(groups, "arms-race")),
                 "the arms race: each generation's champions against each other",
                 VideoSpec::kReel});
  return out;
}

}  // namespace

std::string arms_race_clip(const std::string& replay_file) {
  return "videos/arms-race/" + fs::path(replay_file).stem().string() + ".mp4";
}

std::string arms_race_figure(const std::string& replay_file) {
  return "videos/arms-race/" + fs::path(replay_file).stem().string() + "-paths.svg";
}

ExperimentKind experiment_kind(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": no such experiment directory");
  if (fs::exists(dir / "experiment.json", ec)) return read_experiment_identity(dir)->kind;
  if (fs::exists(dir / "fronts" / "Plast.csv", ec)) return ExperimentKind::kPaper;
  if (fs::is_directory(dir / "runs" / "coevolution-seed-01", ec))
    return ExperimentKind::kCoevolution;
  throw InputError(dir.string() +
                   ": not an experiment directory (neither fronts/Plast.csv of `micro3d "
                   "experiment paper` nor runs/coevolution-seed-01 of `experiment coevolution`)");
}

std::vector<VideoSpec> experiment_videos(
    ExperimentKind kind, const std::map<std::string, std::vector<ReplayFacts>>& groups,
    const std::vector<std::string>& reel_replays) {
  return kind == ExperimentKind::kPaper ? paper_videos(groups, reel_replays)
                                        : coevolution_videos(groups);
}

}  // namespace micro3d
