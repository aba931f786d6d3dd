#pragma once
// Where micro3d-render's files go: base's AtomicFile (complete or not at
// all), with its stream released at once because libavformat and cairo
// write the temporary by name (it keeps the final extension, which they go
// by). A target that cannot be created is the user's bad input.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>

#include "base/atomic_file.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {

inline std::unique_ptr<AtomicFile> create_output(const std::string& path,
                                                 std::string_view extension) {
  // Found now rather than when the finished file cannot be renamed over it.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw BadInput(path + ": is a folder, not a file");
  try {
    auto file = std::make_unique<AtomicFile>(path, extension);
    file->release_stream();
    return file;
  } catch (const IoError& e) {
    throw BadInput(e.what());
  }
}

}  // namespace micro3d::render
