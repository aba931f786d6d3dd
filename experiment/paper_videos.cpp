#include "experiment/paper_videos.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "experiment/paper_replays.hpp"
#include "experiment/video_choice.hpp"
#include "experiment/video_renderer.hpp"
#include "replays/member_replay.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// The replays of DIR/replays/GROUP, as its index lists them.
std::vector<ReplayFacts> group_facts(const fs::path& replays, const std::string& group) {
  std::vector<ReplayFacts> facts;
  for (const auto& r :
       replay::read_replay_index((replays / group / "index.json").string()).replays) {
    const replay::MemberReplay m =
        replay::read_member_replay((replays / group / r.file).string(), r.member_side);
    facts.push_back({group + "/" + r.file, m.role, r.scenario_label, m.member,
                     m.result.damage_done + (1 - m.result.survival)});
  }
  return facts;
}

void render(const PaperContext& c, double speed, const RenderJob& job, const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  run_program(render_command(c.o.render, job, speed, c.o.video_size));
  char took[32];
  std::snprintf(took, sizeof took, "%.1f s",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  c.say("video " + job.output + " (" + what + "): " + took);
}

// A stage rendering `job` of `replays` (relative to DIR/replays) into DIR/videos/VIDEO.
Stage render_stage(const PaperContext& c, double speed, const std::string& job,
                   const std::vector<std::string>& replays, const std::string& video,
                   const std::string& what) {
  const fs::path output = c.out / "videos" / video;
  Stage s{StageKind::kVideo, "video " + video, {}, {output}, {}};
  RenderJob r{job, {}, output.string()};
  for (const auto& file : replays) {
    s.inputs.push_back(c.out / "replays" / file);
    r.inputs.push_back(s.inputs.back().string());
  }
  s.work = [&c, speed, r, what](StageWork& work) {
    render(c, speed, r, what);
    ++work[Work::kClips];
  };
  return s;
}

// A stage drawing the path figure of `replay` (relative to DIR/replays)
// into DIR/videos/FIGURE, which the gallery shows beside the member's video.
Stage figure_stage(const PaperContext& c, const std::string& replay, const std::string& figure) {
  const fs::path input = c.out / "replays" / replay, output = c.out / "videos" / figure;
  Stage s{StageKind::kPathFigure, "figure videos/" + figure, {input}, {output}, {}};
  s.work = [&c, input, output](StageWork& work) {
    run_program(paths_command(c.o.render, input.string(), output.string()));
    ++work[Work::kPathFigures];
    c.say("figure " + output.string() + " (the paths of " + input.filename().string() + ")");
  };
  return s;
}

// The reel shows what the member videos show, one after another (every
// replay of index.json would make a reel several times as long): it writes
// replays/reel.json, then joins the member videos themselves between its
// cards (`micro3d-render reel --clips`: their frames are not drawn and
// encoded a second time).
Stage reel_stage(const PaperContext& c, double speed, const std::vector<std::string>& shown,
                 const std::vector<std::string>& videos) {
  const fs::path index = c.out / "replays" / "reel.json", output = c.out / "videos" / "reel.mp4";
  Stage s{StageKind::kVideo, "video reel.mp4", {}, {index, output}, {}};
  for (const auto& file : shown) s.inputs.push_back(c.out / "replays" / file);
  RenderJob r{"reel", {index.string()}, output.string()};
  for (const auto& video : videos) {
    s.inputs.push_back(c.out / "videos" / video);
    r.clips.push_back(s.inputs.back().string());
  }
  s.work = [&c, speed, shown, r](StageWork& work) {
    replay::write_replay_index(r.inputs.front(), combined_index(c, shown));
    render(c, speed, r, std::to_string(shown.size()) + " replays of replays/reel.json");
    ++work[Work::kClips];
  };
  return s;
}

}  // namespace

double video_speed(double skirmish_seconds) {
  return std::max(kMinSpeed, skirmish_seconds / kMaxClipSeconds);
}

std::vector<Stage> video_stages(const PaperContext& c) {
  const fs::path replays = c.out / "replays";
  fs::create_directories(c.out / "videos");
  std::vector<std::vector<ReplayFacts>> groups;
  for (const std::string& g : replay_groups()) groups.push_back(group_facts(replays, g));
  const replay::Metadata meta =
      replay::ReplayReader((replays / groups.front().front().file).string()).metadata();
  const double speed = video_speed(meta.tick_limit * meta.dt);
  std::vector<Stage> stages;
  std::vector<std::string> shown, videos;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (const VideoChoice& v : member_videos(replay_groups()[g], groups[g])) {
      shown.push_back(v.replay);
      videos.push_back(v.video);
      stages.push_back(render_stage(c, speed, "video", {v.replay}, v.video, v.what));
      stages.push_back(figure_stage(c, v.replay, v.figure));
    }
  // P_last's members side by side, on the scenario where they do the most together.
  const CompareChoice compare = compare_choice(groups.front());
  if (compare.replays.size() >= 2)
    stages.push_back(render_stage(c, speed, "compare", compare.replays, "compare-plast.mp4",
                                  std::to_string(compare.replays.size()) +
                                      " members of P_last on " + compare.scenario_label));
  else
    c.say("no compare-plast.mp4: P_last has a single member");
  stages.push_back(reel_stage(c, speed, shown, videos));
  return stages;
}

}  // namespace micro3d
