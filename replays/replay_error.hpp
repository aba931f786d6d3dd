#pragma once
// A replay file that cannot be read: truncated, corrupted, foreign or of an
// unknown version. what() is one line naming the file and the byte offset.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace micro3d::replay {

class ReplayError : public std::runtime_error {
 public:
  ReplayError(const std::string& file, std::uint64_t offset, const std::string& message)
      : std::runtime_error(file + ": byte offset " + std::to_string(offset) + ": " + message),
        offset_(offset) {}
  // An error not tied to a place in the file (cannot open, cannot write).
  ReplayError(const std::string& file, const std::string& message)
      : std::runtime_error(file + ": " + message) {}

  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_ = 0;
};

}  // namespace micro3d::replay
