#pragma once
// What the renderer's benchmarks share: their scratch files, and the
// reference they measure encoding against, ffmpeg's libx264 encoding raw
// BGRA frames with the settings of micro3d-render's MP4 sink (BT.709 tags,
// +faststart).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace micro3d::render::bench {

// A file in the temporary directory, named for the benchmark and process.
inline std::string scratch_path(const std::string& benchmark, const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("micro3d_" + benchmark + "_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// The ffmpeg command line: frames of width x height from `input` (a path,
// or "-" for standard input) to `out` at `preset` and `crf`.
inline std::string x264_reference_command(const std::string& input, int width, int height, int fps,
                                          const std::string& preset, int crf,
                                          const std::string& out) {
  char command[2048];
  std::snprintf(command, sizeof command,
                "ffmpeg -y -loglevel error -f rawvideo -pix_fmt bgra -s %dx%d -r %d -i %s "
                "-c:v libx264 -preset %s -crf %d -pix_fmt yuv420p -colorspace bt709 "
                "-color_primaries bt709 -color_trc bt709 -movflags +faststart %s",
                width, height, fps, input.c_str(), preset.c_str(), crf, out.c_str());
  return command;
}

}  // namespace micro3d::render::bench
