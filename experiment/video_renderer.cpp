#include "experiment/video_renderer.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "base/input_error.hpp"
#include "base/text_formats.hpp"

extern char** environ;

namespace micro3d {
namespace {

namespace fs = std::filesystem;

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

// `name` in the directories of $PATH (an empty entry is the current one).
std::optional<std::string> in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate =
        fs::path(colon > start ? dirs.substr(start, colon - start) : ".") / name;
    if (is_executable(candidate)) return candidate.string();
    start = colon + 1;
  }
  return std::nullopt;
}

}  // namespace

std::string find_renderer(const std::string& given, const std::string& self_dir) {
  const std::string how =
      "; pass --render PATH to micro3d-render, or --no-videos to skip the videos";
  if (!given.empty()) {
    if (given.find('/') == std::string::npos) {
      if (const auto found = in_path(given)) return *found;
    } else if (is_executable(given)) {
      return given;
    }
    throw InputError("--render " + given + ": no such executable file" + how);
  }
  fs::path dir = self_dir;
  std::string self = "this program";
  if (dir.empty()) {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) dir = exe.parent_path(), self = exe.string();
  } else {
    self = dir.string() + "/";
  }
  if (!dir.empty())
    for (const fs::path& candidate :
         {dir / "micro3d-render", dir.parent_path() / "render" / "micro3d-render"})
      if (is_executable(candidate)) return candidate.string();
  throw InputError("micro3d-render is neither next to " + self + " nor in ../render/" + how);
}

void check_video_size(const std::string& size) {
  if (size.empty()) return;
  const std::optional<FrameSize> parsed = parse_frame_size(size);
  const int w = parsed ? parsed->width : 0, h = parsed ? parsed->height : 0;
  if (!parsed || w < 16 || h < 16 || w > 7680 || h > 4320 || w % 2 || h % 2)
    throw InputError("--video-size '" + size +
                     "': expected WIDTHxHEIGHT, even numbers from 16x16 to 7680x4320");
}

std::vector<std::string> render_command(const std::string& renderer, const RenderJob& job,
                                        double speed, const std::string& size) {
  std::vector<std::string> args{renderer, job.job};
  args.insert(args.end(), job.inputs.begin(), job.inputs.end());
  args.insert(args.end(), {"-o", job.output, "--quiet"});
  char s[32];
  std::snprintf(s, sizeof s, "%g", speed);
  args.insert(args.end(), {"--speed", s});
  if (!size.empty()) args.insert(args.end(), {"--size", size});
  if (!job.clips.empty()) {
    args.push_back("--clips");
    args.insert(args.end(), job.clips.begin(), job.clips.end());
  }
  return args;
}

std::vector<std::string> paths_command(const std::string& renderer, const std::string& replay,
                                       const std::string& output) {
  return {renderer, "paths", replay, "-o", output};
}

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

}  // namespace micro3d
