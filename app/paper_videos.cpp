#include "app/paper_videos.hpp"
#include "base/text_formats.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/member_recording.hpp"
#include "base/input_error.hpp"
#include "evolve/run_files.hpp"

extern char** environ;

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Every video plays at least this many game seconds per video second (the
// render style's default), and faster when the experiment's tick limit is
// longer than this many video seconds at that speed: a full-scale 300-s
// skirmish plays at 10x in 30 s.
constexpr double kMinSpeed = 4;
constexpr double kMaxClipSeconds = 30;

void say(const PaperExperimentOptions& o, const std::string& line) {
  if (!o.quiet) std::fprintf(stderr, "experiment: %s\n", line.c_str());
}

bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string command_line(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) {
    if (!s.empty()) s += ' ';
    s += a.find(' ') == std::string::npos ? a : "'" + a + "'";
  }
  return s;
}

// Runs args[0] with args (no shell), waits for it and throws unless it
// exits with status 0. Its own messages go to our stderr.
void run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0)
    throw std::runtime_error("cannot start `" + command_line(args) + "`: " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      throw std::runtime_error("`" + command_line(args) + "`: waitpid: " + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFSIGNALED(status))
    throw std::runtime_error("`" + command_line(args) + "` was killed by signal " +
                             std::to_string(WTERMSIG(status)));
  throw std::runtime_error("`" + command_line(args) + "` failed (exit status " +
                           std::to_string(WEXITSTATUS(status)) + ")");
}

// How much happens in a skirmish: the damage both sides dealt, each as a
// share of the other side's starting hp.
double action(const RecordedReplay& r) {
  return r.damage_done + (1 - r.survival);
}

struct Recorded {
  std::string dir;  // "vultures" or "zealots", under OUT/replays
  RecordingResult result;
};

// Records `members` of `front` on the training scenarios of `run` (its
// configuration, placements and fixed controller) into OUT/replays/DIR.
Recorded record_group(const PaperExperimentOptions& o, const fs::path& out, const std::string& dir,
                      const RecordableRun& run, const std::vector<Individual>& front,
                      const std::vector<std::string>& members, const std::string& origin) {
  MemberRecording r =
      recording_of(run, front, members, "training", origin, (out / "replays" / dir).string());
  r.keep_existing = true;
  r.progress = [&o, &dir](const std::string& line) { say(o, "replay " + dir + " " + line); };
  Recorded rec{dir, record_members(r)};
  const int total = static_cast<int>(rec.result.replays.size());
  if (rec.result.recorded < total)
    say(o, "replays/" + dir + ": " + std::to_string(total - rec.result.recorded) + " of " +
               std::to_string(total) + " replays already recorded");
  return rec;
}

nlohmann::json read_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(read_file(path.string()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

// OUT/replays/NAME: the replays of the groups (those named in `only`, when
// it is not empty), in the format of micro3d record's index (files relative
// to OUT/replays), which micro3d-render's reel reads.
fs::path write_combined_index(const fs::path& out, const std::string& scale,
                              const std::vector<Recorded>& groups, const std::string& name,
                              const std::vector<std::string>& only) {
  nlohmann::json index;
  index["run"] = out.string();
  index["experiment"] = "micro3d paper experiment (" + scale + " scale)";
  index["scenarios"] = "training";
  index["replays"] = nlohmann::json::array();
  for (const auto& g : groups) {
    const nlohmann::json part = read_json(out / "replays" / g.dir / "index.json");
    for (nlohmann::json entry : part.at("replays")) {
      entry["file"] = g.dir + "/" + entry.at("file").get<std::string>();
      if (!only.empty() && std::find(only.begin(), only.end(), entry["file"]) == only.end())
        continue;
      entry["evolving_side"] = part.at("evolving_side");
      index["replays"].push_back(std::move(entry));
    }
  }
  const fs::path path = out / "replays" / name;
  write_file_if_changed(path.string(), index.dump(2) + "\n");
  return path;
}

class Renderer {
 public:
  Renderer(const PaperExperimentOptions& o, double speed) : o_(o), speed_(speed) {}

  // Renders `job` (video, compare or reel) of `inputs` into `output` unless
  // it exists.
  void render(const std::string& job, const std::vector<std::string>& inputs,
              const fs::path& output, const std::string& what) {
    std::error_code ec;
    if (fs::exists(output, ec)) {
      ++kept_;
      return;
    }
    std::vector<std::string> args{o_.render, job};
    args.insert(args.end(), inputs.begin(), inputs.end());
    args.insert(args.end(), {"-o", output.string(), "--quiet"});
    char speed[32];
    std::snprintf(speed, sizeof speed, "%g", speed_);
    args.insert(args.end(), {"--speed", speed});
    if (!o_.video_size.empty()) args.insert(args.end(), {"--size", o_.video_size});
    const auto start = std::chrono::steady_clock::now();
    run_program(args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.1f s", seconds);
    say(o_, "video " + output.string() + " (" + what + "): " + took);
    ++rendered_;
  }
  int kept() const { return kept_; }
  int rendered() const { return rendered_; }

 private:
  const PaperExperimentOptions& o_;
  double speed_;
  int kept_ = 0, rendered_ = 0;
};

// One video per member, each on the scenario with the most action; returns
// those replays (relative to OUT/replays), which make the reel.
std::vector<std::string> member_videos(Renderer& renderer, const fs::path& out, const Recorded& g) {
  std::vector<std::string> shown;
  const auto& replays = g.result.replays;
  for (std::size_t k = 0; k < replays.size();) {
    std::size_t end = k, best = k;
    while (end < replays.size() && replays[end].member == replays[k].member &&
           replays[end].role == replays[k].role) {
      if (action(replays[end]) > action(replays[best])) best = end;
      ++end;
    }
    const RecordedReplay& r = replays[best];
    shown.push_back(g.dir + "/" + r.file);
    renderer.render("video", {(out / "replays" / g.dir / r.file).string()},
                    out / "videos" / (g.dir + "-" + r.role + "-" + r.scenario_label + ".mp4"),
                    "member " + std::to_string(r.member) + ", " + r.role + ", " + r.scenario_label);
    k = end;
  }
  return shown;
}

// P_last's members side by side on the scenario where they do the most, together.
void compare_video(const PaperExperimentOptions& o, Renderer& renderer, const fs::path& out,
                   const Recorded& g) {
  const auto& replays = g.result.replays;
  std::vector<std::string> labels;
  for (const auto& r : replays)
    if (std::find(labels.begin(), labels.end(), r.scenario_label) == labels.end())
      labels.push_back(r.scenario_label);
  std::string best;
  double best_action = -1;
  for (const auto& label : labels) {
    double sum = 0;
    for (const auto& r : replays)
      if (r.scenario_label == label) sum += action(r);
    if (sum > best_action) best_action = sum, best = label;
  }
  std::vector<std::string> inputs;
  for (const auto& r : replays)
    if (r.scenario_label == best) inputs.push_back((out / "replays" / g.dir / r.file).string());
  if (inputs.size() < 2) {
    say(o, "no compare-plast.mp4: P_last has a single member");
    return;
  }
  renderer.render("compare", inputs, out / "videos" / "compare-plast.mp4",
                  std::to_string(inputs.size()) + " members of P_last on " + best);
}

}  // namespace

std::string find_renderer(const std::string& given) {
  const std::string how =
      "; pass --render PATH to micro3d-render, or --no-videos to skip the videos";
  if (!given.empty()) {
    if (given.find('/') == std::string::npos) {
      const char* path = std::getenv("PATH");
      std::string dirs = path ? path : "";
      for (std::size_t start = 0; start <= dirs.size();) {
        const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
        const fs::path candidate =
            fs::path(colon > start ? dirs.substr(start, colon - start) : ".") / given;
        if (is_executable(candidate)) return candidate.string();
        start = colon + 1;
      }
    } else if (is_executable(given)) {
      return given;
    }
    throw InputError("--render " + given + ": no such executable file" + how);
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = self.parent_path();
    for (const fs::path& candidate :
         {dir / "micro3d-render", dir.parent_path() / "render" / "micro3d-render"})
      if (is_executable(candidate)) return candidate.string();
  }
  throw InputError("micro3d-render is neither next to " + (ec ? "this program" : self.string()) +
                   " nor in ../render/" + how);
}

void check_video_size(const std::string& size) {
  if (size.empty()) return;
  const std::optional<FrameSize> parsed = parse_frame_size(size);
  const int w = parsed ? parsed->width : 0, h = parsed ? parsed->height : 0;
  if (!parsed || w < 16 || h < 16 || w > 7680 || h > 4320 || w % 2 || h % 2)
    throw InputError("--video-size '" + size +
                     "': expected WIDTHxHEIGHT, even numbers from 16x16 to 7680x4320");
}

void record_paper_videos(const PaperExperimentOptions& o, const SimConfig& sim) {
  const fs::path out(o.out);
  // P_last's extremes and knee, with seed 1's run: its configuration,
  // tick limit, placements (its last generation's) and fixed controller.
  const fs::path seed1 = out / "runs" / "vultures-seed-01";
  const RecordableRun vultures = load_recordable_run(seed1.string(), sim.dir);
  const fs::path plast_file = out / "fronts" / "Plast.csv";
  const std::vector<Individual> plast =
      read_population_csv(plast_file.string(), {"damage_done", "survival"});
  // With shared placements every run trained on the same maps, so seed 1's
  // run replays each member of P_last exactly as it was scored.
  if (vultures.experiment.placements != Placements::kShared)
    say(o,
        "note: the runs did not share placements; P_last's members from runs other than "
        "seed 1 are replayed on seed 1's placements, not on the ones they were scored on");
  std::vector<Recorded> groups;
  groups.push_back(
      record_group(o, out, "vultures", vultures, plast, {"extremes", "knee"}, plast_file.string()));
  // The zealot run's extremes, as `micro3d record --run DIR --members extremes`.
  const fs::path zealot_run = out / "runs" / "zealots-seed-01";
  const RecordableRun zealots = load_recordable_run(zealot_run.string(), sim.dir);
  groups.push_back(
      record_group(o, out, "zealots", zealots, zealots.front, {"extremes"}, zealot_run.string()));
  write_combined_index(out, o.scale, groups, "index.json", {});
  if (o.no_videos) return;

  const double limit_seconds = vultures.spec.model.world.tick_limit * vultures.spec.model.world.dt;
  Renderer renderer(o, std::max(kMinSpeed, limit_seconds / kMaxClipSeconds));
  fs::create_directories(out / "videos");
  std::vector<std::string> shown;
  for (const auto& g : groups) {
    const std::vector<std::string> files = member_videos(renderer, out, g);
    shown.insert(shown.end(), files.begin(), files.end());
  }
  compare_video(o, renderer, out, groups.front());
  // The reel shows what the member videos show, one after another: every
  // replay of index.json would be a reel several times as long.
  const fs::path reel_index = write_combined_index(out, o.scale, groups, "reel.json", shown);
  renderer.render("reel", {reel_index.string()}, out / "videos" / "reel.mp4",
                  std::to_string(shown.size()) + " replays of replays/reel.json");
  if (renderer.kept() > 0)
    say(o, "videos: " + std::to_string(renderer.kept()) + " already rendered in " +
               (out / "videos").string());
}

}  // namespace micro3d
