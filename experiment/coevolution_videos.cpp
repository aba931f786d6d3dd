#include "experiment/coevolution_videos.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "base/input_error.hpp"
#include "experiment/gallery_videos.hpp"
#include "experiment/paper_videos.hpp"
#include "experiment/stage_experiment.hpp"
#include "experiment/stage_fronts.hpp"
#include "experiment/video_renderer.hpp"
#include "micro/experiment_setup.hpp"
#include "recorder/replay_recorder.hpp"
#include "recorder/skirmish_inputs.hpp"
#include "replays/replay_index.hpp"
#include "replays/replay_reader.hpp"
#include "rundir/run_directory.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// The reel scenario's index among the run's training scenarios.
int reel_scenario_index(const CoevolutionContext& c, const CoevolutionSpec& spec) {
  const auto& s = spec.scenarios;
  const auto it = std::find(s.begin(), s.end(), c.scale.reel_scenario);
  if (it == s.end())
    throw InputError(c.settings.file + ": reel_scenario '" + c.scale.reel_scenario +
                     "' is not a training scenario of " + spec.file);
  return static_cast<int>(it - s.begin());
}

// The champion's place in its generation's first front, sorted by damage
// done (replay::MemberInfo's front_index and front_size).
std::pair<int, int> front_place(const fs::path& side_dir, const Champion& ch) {
  std::vector<Individual> front;
  for (const Individual& m : read_population_csv(
           (side_dir / generation_file_name(ch.generation)).string(), {"damage_done", "survival"}))
    if (m.rank == 0) front.push_back(m);
  std::stable_sort(front.begin(), front.end(), [](const Individual& a, const Individual& b) {
    return a.objectives[0] < b.objectives[0];
  });
  for (std::size_t k = 0; k < front.size(); ++k)
    if (front[k].id == ch.member.id) return {static_cast<int>(k), static_cast<int>(front.size())};
  return {0, static_cast<int>(front.size())};
}

std::string id_text(const Champion& ch) {
  return std::to_string(ch.member.id);
}

// "co-evolved, generation 74 (id 8)": a champion as videos name its side.
// The generation first: the HUD's controller line has room for about 38
// characters at 720p, and the generation is what an arms race is about.
std::string champion_label(const Champion& ch) {
  return "co-evolved, generation " + std::to_string(ch.generation) + " (id " + id_text(ch) + ")";
}

// A skirmish of the player champion `ch` of run `r` against `opponent` on
// scenario `k` of the run, recorded into `path`, the replay naming the
// champion as its member with `role`.
void record_champion(const CoevolutionContext& c, const CoevolutionResult& r, const Champion& ch,
                     const std::string& role, const ControllerSource& opponent, int k,
                     const fs::path& path) {
  const MicroGameSpec& g = r.game->spec();
  const std::string scenario = r.spec.scenarios[k];
  const std::uint64_t seed = r.game->placement_seed(k, r.stored.generation);
  const SkirmishSetup setup = setup_from_config(
      c.sim, scenario, seed, g.model.world.tick_limit,
      {chromosome_source(bits_to_string(ch.member.genome), champion_label(ch)), opponent});
  replay::Metadata meta = metadata_of(setup);
  const auto [index, size] = front_place(r.dir / "player", ch);
  meta.member = {true,
                 "runs/" + r.dir.filename().string() + "/player",
                 role,
                 ch.member.id,
                 ch.member.objectives[0],
                 ch.member.objectives[1],
                 index,
                 size,
                 0};  // the player champion
  const PreparedSkirmish p = prepare(setup, c.sim.dir);
  ReplayRecorder recorder(path.string(), meta);
  const Outcome o = run_skirmish(p.model, p.scenario, p.seed, &recorder);
  const SideObjectives obj = objectives_of(o, 0);
  char line[320];
  std::snprintf(line, sizeof line, "replay %s: %d ticks, damage done %.3f, survival %.3f",
                path.filename().c_str(), o.ticks, obj.damage_done, obj.survival);
  c.say(line);
}

std::string three(int g) {
  char s[16];
  std::snprintf(s, sizeof s, "%03d", g);
  return s;
}

std::string title(const CoevolutionContext& c, const std::string& what) {
  return "micro3d co-evolution: " + what + " (" + c.scale.name + " scale, seed 1)";
}

void record_arms_race(const CoevolutionContext& c, StageWork& work) {
  const CoevolutionResult r = read_coevolution_result(c, c.coevolution_run(1));
  const int k = reel_scenario_index(c, r.spec);
  const fs::path dir = c.out / "replays" / "arms-race";
  fs::create_directories(dir);
  replay::ReplayIndex index;
  index.title = title(c, "the arms race");
  // Reel generations whose two champions are the chromosomes of the one
  // before play the same skirmish (one scenario, one seed): one replay
  // stands for the run of them, named for its first and labelled with its
  // span, so the reel neither shows a game twice nor loses the last
  // generation.
  auto same_pair = [&](int a, int b) {
    return r.stored.champions[0][a].member.genome == r.stored.champions[0][b].member.genome &&
           r.stored.champions[1][a].member.genome == r.stored.champions[1][b].member.genome;
  };
  for (const auto& [g, last] :
       distinct_pairings(reel_generations(r.stored.generation, c.scale.reel_every), same_pair)) {
    const Champion& p = r.stored.champions[0][g];
    const Champion& o = r.stored.champions[1][g];
    const std::string name = "gen-" + three(g) + "_id" + id_text(p) + "_vs_id" + id_text(o) + "_" +
                             r.spec.scenarios[k] + ".m3r";
    const std::string when = g == last ? "generation " + std::to_string(g) + " champion"
                                       : "generations " + std::to_string(g) + " to " +
                                             std::to_string(last) + " champion";
    record_champion(c, r, p, when + " vs id " + id_text(o),
                    chromosome_source(bits_to_string(o.member.genome), champion_label(o)), k,
                    dir / name);
    ++work[Work::kReplaySkirmishes];
    index.replays.push_back({name, 0, r.spec.scenarios[k]});
  }
  replay::write_replay_index((dir / "index.json").string(), index);
}

// The final player champion of `r` against each opponent, on scenario `k`,
// into `dir`.
struct Versus {
  std::string file, role;
  ControllerSource opponent;
};
void record_versus(const CoevolutionContext& c, const CoevolutionResult& r, int k,
                   const fs::path& dir, const std::string& what, const std::vector<Versus>& all,
                   StageWork& work) {
  fs::create_directories(dir);
  const Champion& p = r.final_champion(0);
  replay::ReplayIndex index;
  index.title = title(c, what);
  for (const Versus& v : all) {
    const std::string name = v.file + "_id" + id_text(p) + "_" + r.spec.scenarios[k] + ".m3r";
    record_champion(c, r, p, v.role, v.opponent, k, dir / name);
    ++work[Work::kReplaySkirmishes];
    index.replays.push_back({name, 0, r.spec.scenarios[k]});
  }
  replay::write_replay_index((dir / "index.json").string(), index);
}

Individual most_damage_member(const fs::path& run) {
  return front_member(read_front(run / "front.csv"),
                      "runs/" + run.filename().string() + "/front.csv", "most-damage-done");
}

void record_final(const CoevolutionContext& c, StageWork& work) {
  const CoevolutionResult r = read_coevolution_result(c, c.coevolution_run(1));
  const Champion& o = r.final_champion(1);
  const Individual one_z = most_damage_member(c.zealot_run());
  record_versus(
      c, r, reel_scenario_index(c, r.spec), c.out / "replays" / "final",
      "the final champion against each opponent",
      {{"vs-baseline", "final champion vs baseline FZealots", baseline_source(c.sim)},
       {"vs-one-sided-zealots",
        "final champion vs one-sided FZealot id " + std::to_string(one_z.id),
        chromosome_source(bits_to_string(one_z.genome),
                          "one-sided " + member_label(one_z, c.zealot_run() / "front.csv"))},
       {"vs-coevolved-zealots", "final champion vs co-evolved FZealot champion id " + id_text(o),
        chromosome_source(bits_to_string(o.member.genome), champion_label(o))}},
      work);
}

// The mixed run's final player champion against the baseline mix, the
// one-sided mixed member (driving the opponent's side, of the same
// composition) and the final opponent champion, on the mixed run's first
// training scenario.
void record_mixed_final(const CoevolutionContext& c, StageWork& work) {
  const CoevolutionResult r = read_coevolution_result(c, c.mixed_run());
  const Champion& o = r.final_champion(1);
  const Individual one = most_damage_member(c.mixed_reference_run());
  record_versus(
      c, r, 0, c.out / "replays" / "mixed-final",
      "mixed sides: the final champion against each opponent",
      {{"vs-baseline", "final mixed champion vs baseline mix", baseline_source(c.sim)},
       {"vs-one-sided-mix", "final mixed champion vs one-sided mix id " + std::to_string(one.id),
        chromosome_source(bits_to_string(one.genome),
                          "one-sided " + member_label(one, c.mixed_reference_run() / "front.csv"))},
       {"vs-coevolved-mix", "final mixed champion vs co-evolved mix champion id " + id_text(o),
        chromosome_source(bits_to_string(o.member.genome), champion_label(o))}},
      work);
}

std::vector<std::string> indexed_files(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& r : replay::read_replay_index((dir / "index.json").string()).replays)
    files.push_back((dir / r.file).string());
  return files;
}

void render(const CoevolutionContext& c, const RenderJob& job, double speed, StageWork& work) {
  const auto start = std::chrono::steady_clock::now();
  run_program(render_command(c.o.render, job, speed, c.o.video_size));
  char took[32];
  std::snprintf(took, sizeof took, "%.1f s",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  c.say("video " + job.output + ": " + took);
  ++work[Work::kClips];
}

double speed_of(const std::string& replay_file) {
  const replay::Metadata meta = replay::ReplayReader(replay_file).metadata();
  return video_speed(meta.tick_limit * meta.dt);
}

}  // namespace

std::vector<int> reel_generations(int last, int every) {
  std::vector<int> g;
  for (int k = 0; k <= last; k += every) g.push_back(k);
  if (g.empty() || g.back() != last) g.push_back(last);
  return g;
}

std::vector<std::pair<int, int>> distinct_pairings(const std::vector<int>& generations,
                                                   const std::function<bool(int, int)>& same) {
  std::vector<std::pair<int, int>> runs;
  for (std::size_t i = 0; i < generations.size();) {
    std::size_t j = i;
    while (j + 1 < generations.size() && same(generations[i], generations[j + 1])) ++j;
    runs.emplace_back(generations[i], generations[j]);
    i = j + 1;
  }
  return runs;
}

std::vector<Stage> coevolution_replay_stages(const CoevolutionContext& c) {
  const fs::path run = c.coevolution_run(1);
  const std::vector<fs::path> inputs{c.settings.file, run / "checkpoint.json",
                                     run / "champions.csv"};
  std::vector<fs::path> final_inputs = inputs;
  final_inputs.push_back(c.zealot_run() / "front.csv");
  return {{StageKind::kReplays,
           "replays arms-race",
           inputs,
           {c.out / "replays" / "arms-race" / "index.json"},
           [&c](StageWork& work) { record_arms_race(c, work); }},
          {StageKind::kReplays,
           "replays final",
           final_inputs,
           {c.out / "replays" / "final" / "index.json"},
           [&c](StageWork& work) { record_final(c, work); }},
          {StageKind::kReplays,
           "replays mixed-final",
           {c.mixed_run() / "checkpoint.json", c.mixed_run() / "champions.csv",
            c.mixed_reference_run() / "front.csv", c.settings.file},
           {c.out / "replays" / "mixed-final" / "index.json"},
           [&c](StageWork& work) { record_mixed_final(c, work); }}};
}

std::vector<Stage> coevolution_video_stages(const CoevolutionContext& c) {
  fs::create_directories(c.out / "videos");
  const fs::path arms = c.out / "replays" / "arms-race", fin = c.out / "replays" / "final";
  const std::vector<std::string> final_files = indexed_files(fin);
  const double speed = speed_of(final_files.front());
  // Joined from the gallery's arms-race clips, rendered before these stages
  // (experiment/gallery_stage.hpp): the reel's clips are those videos.
  RenderJob reel{
      "reel", {(arms / "index.json").string()}, (c.out / "videos" / "arms-race.mp4").string()};
  const std::vector<std::string> arms_files = indexed_files(arms);
  for (const std::string& f : arms_files)
    reel.clips.push_back(
        (c.out / arms_race_clip("arms-race/" + fs::path(f).filename().string())).string());
  const RenderJob compare{"compare", final_files,
                          (c.out / "videos" / "compare-final.mp4").string()};
  const fs::path mixed = c.out / "replays" / "mixed-final";
  const std::vector<std::string> mixed_files = indexed_files(mixed);
  const RenderJob compare_mixed{"compare", mixed_files,
                                (c.out / "videos" / "compare-mixed.mp4").string()};
  const double mixed_speed = speed_of(mixed_files.front());
  Stage reel_stage{
      StageKind::kVideo, "video arms-race.mp4", {arms / "index.json"}, {reel.output}, {}};
  for (const std::string& f : arms_files) reel_stage.inputs.push_back(f);
  for (const std::string& clip : reel.clips) reel_stage.inputs.push_back(clip);
  reel_stage.work = [&c, reel, speed](StageWork& work) { render(c, reel, speed, work); };
  Stage compare_stage{
      StageKind::kVideo, "video compare-final.mp4", {fin / "index.json"}, {compare.output}, {}};
  for (const std::string& f : final_files) compare_stage.inputs.push_back(f);
  compare_stage.work = [&c, compare, speed](StageWork& work) { render(c, compare, speed, work); };
  Stage mixed_stage{StageKind::kVideo,
                    "video compare-mixed.mp4",
                    {mixed / "index.json"},
                    {compare_mixed.output},
                    {}};
  for (const std::string& f : mixed_files) mixed_stage.inputs.push_back(f);
  mixed_stage.work = [&c, compare_mixed, mixed_speed](StageWork& work) {
    render(c, compare_mixed, mixed_speed, work);
  };
  return {reel_stage, compare_stage, mixed_stage};
}

}  // namespace micro3d
