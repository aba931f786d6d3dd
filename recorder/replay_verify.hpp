#pragma once
// `replay verify`: simulates a replay's skirmish again from the inputs it
// carries and compares every tick with the file.
#include <string>

namespace micro3d {

struct VerifyResult {
  bool matches = false;
  int frames_checked = 0;
  std::string difference;  // the first, when !matches: "tick T, unit U: x file ... simulated ..."
};

// Throws replay::ReplayError for a damaged file and InputError for inputs
// that no longer parse.
VerifyResult verify_replay(const std::string& path);

}  // namespace micro3d
