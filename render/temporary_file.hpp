#pragma once
// A file written under a temporary name beside its final path, so that no
// reader ever sees it half-written and a failed render leaves nothing behind:
// commit() renames it into place; destroyed uncommitted, it removes itself.
// The temporary keeps the final extension because some writers (libavformat)
// and readers go by it.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "render/render_error.hpp"

namespace micro3d::render {

class TemporaryFile {
 public:
  // `extension` includes the dot: ".mp4".
  TemporaryFile(std::string final_path, const std::string& extension)
      : final_(std::move(final_path)),
        temporary_(final_ + ".tmp." + std::to_string(::getpid()) + extension) {
    // Found now rather than when the finished file cannot be renamed over it.
    std::error_code ignored;
    if (std::filesystem::is_directory(final_, ignored)) {
      throw BadInput(final_ + ": is a folder, not a file");
    }
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (!committed_) std::remove(temporary_.c_str());
  }

  const std::string& path() const { return temporary_; }
  const std::string& final_path() const { return final_; }

  void commit() {
    if (std::rename(temporary_.c_str(), final_.c_str()) != 0) {
      throw RenderFailure(final_ +
                          ": cannot move the finished file into place: " + std::strerror(errno));
    }
    committed_ = true;
  }

 private:
  std::string final_;
  std::string temporary_;
  bool committed_ = false;
};

}  // namespace micro3d::render
