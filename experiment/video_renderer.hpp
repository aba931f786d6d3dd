#pragma once
// micro3d-render as a separate program (spawned, never linked: the
// experiment does not depend on render/): finding it, and running one of
// its jobs.
#include <string>
#include <vector>

namespace micro3d {

// The micro3d-render to run: `given` (a path, or a name looked up in PATH),
// else micro3d-render in `self_dir` (the directory of the running program),
// else in self_dir/../render/ (the build tree). Throws InputError (one line:
// how to pass --render or --no-videos) when there is none. `self_dir` empty:
// the running program's, from /proc/self/exe.
std::string find_renderer(const std::string& given, const std::string& self_dir = "");

// Throws InputError unless `size` is empty or WIDTHxHEIGHT with even
// numbers from 16x16 to 7680x4320.
void check_video_size(const std::string& size);

// One job of micro3d-render ("video", "compare" or "reel") of `inputs`
// into `output`; a reel may be joined from its replays' rendered `clips`.
struct RenderJob {
  std::string job;
  std::vector<std::string> inputs;
  std::string output;
  std::vector<std::string> clips = {};
};

// The command line: RENDERER JOB INPUTS -o OUTPUT --quiet --speed S [--size WxH]
// [--clips CLIPS...].
std::vector<std::string> render_command(const std::string& renderer, const RenderJob& job,
                                        double speed, const std::string& size);

// The path figure of one replay: RENDERER paths REPLAY -o OUTPUT (.svg or
// .png; docs/RENDER.md, "Trajectories").
std::vector<std::string> paths_command(const std::string& renderer, const std::string& replay,
                                       const std::string& output);

// Runs args[0] with args (no shell), waits for it and throws
// std::runtime_error unless it exits with status 0. Its messages go to our
// stderr.
void run_program(const std::vector<std::string>& args);

}  // namespace micro3d
