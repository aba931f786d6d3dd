#include "experiment/paper_replays.hpp"

#include <algorithm>

#include "experiment/recording_member.hpp"
#include "experiment/stage_fronts.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Records `members` of `front` on the training scenarios of `run` into
// DIR/replays/GROUP, keeping the replays already there.
void record_group(const PaperContext& c, const std::string& group, const RecordableRun& run,
                  const std::vector<Individual>& front, const std::vector<std::string>& members,
                  const std::string& origin, StageWork& work) {
  MemberRecording r =
      recording_of(run, front, members, "training", origin, (c.out / "replays" / group).string());
  r.keep_existing = true;
  r.progress = [&c, &group](const std::string& line) { c.say("replay " + group + " " + line); };
  const RecordingResult result = record_members(r);
  work[Work::kReplaySkirmishes] += result.recorded;
  const int total = static_cast<int>(result.index.replays.size());
  if (result.recorded < total)
    c.say("replays/" + group + ": " + std::to_string(total - result.recorded) + " of " +
          std::to_string(total) + " replays already recorded");
}

void record_replays(const PaperContext& c, const fs::path& zealot_run, StageWork& work) {
  const fs::path seed1 = c.out / "runs" / "vultures-seed-01";
  const RecordableRun vultures = load_recordable_run(seed1.string(), c.sim.dir);
  const fs::path plast_file = c.out / "fronts" / "Plast.csv";
  const std::vector<Individual> plast = read_front(plast_file);
  // With shared placements every run trained on the same maps, so seed 1's
  // run replays each member of P_last exactly as it was scored.
  if (vultures.experiment.placements != Placements::kShared)
    c.say(
        "note: the runs did not share placements; P_last's members from runs other than "
        "seed 1 are replayed on seed 1's placements, not on the ones they were scored on");
  record_group(c, "vultures", vultures, plast, {"extremes", "knee"}, plast_file.string(), work);
  // The zealot run's extremes, as `micro3d record --run DIR --members extremes`.
  const RecordableRun zealots = load_recordable_run(zealot_run.string(), c.sim.dir);
  record_group(c, "zealots", zealots, zealots.front, {"extremes"}, zealot_run.string(), work);
  replay::write_replay_index((c.out / "replays" / "index.json").string(), combined_index(c, {}));
}

}  // namespace

const std::vector<std::string>& replay_groups() {
  static const std::vector<std::string> groups{"vultures", "zealots"};
  return groups;
}

std::string experiment_title(const PaperContext& c) {
  return "micro3d paper experiment (" + c.scale.name + " scale)";
}

replay::ReplayIndex combined_index(const PaperContext& c, const std::vector<std::string>& only) {
  replay::ReplayIndex index;
  index.title = experiment_title(c);
  for (const std::string& group : replay_groups()) {
    const fs::path dir = c.out / "replays" / group;
    for (replay::IndexedReplay r :
         replay::read_replay_index((dir / "index.json").string()).replays) {
      r.file = group + "/" + r.file;
      if (only.empty() || std::find(only.begin(), only.end(), r.file) != only.end())
        index.replays.push_back(std::move(r));
    }
  }
  return index;
}

Stage replays_stage(const PaperContext& c, const fs::path& zealot_run) {
  const fs::path seed1 = c.out / "runs" / "vultures-seed-01";
  const fs::path replays = c.out / "replays";
  return {StageKind::kReplays,
          "replays",
          {seed1 / "run.yaml", seed1 / "checkpoint.json", c.out / "fronts" / "Plast.csv",
           zealot_run / "run.yaml", zealot_run / "checkpoint.json", zealot_run / "front.csv"},
          {replays / "vultures" / "index.json", replays / "zealots" / "index.json",
           replays / "index.json"},
          [&c, zealot_run](StageWork& work) { record_replays(c, zealot_run, work); }};
}

}  // namespace micro3d
