#pragma once
// A stage of `micro3d experiment paper` declares the files it reads and the
// files it writes, and one rule decides whether it is already done, make's:
// every output exists and none is older than any input. Every output is
// written atomically, so a file that exists is whole; a stage that runs
// writes all its outputs afresh, so afterwards it is done. Resuming is
// running the stages again: the done ones are skipped, the rest continue
// (an evolution run from its checkpoint, the replays keeping those already
// recorded).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace micro3d {

struct Stage {
  std::string name;  // in progress lines: "fronts", "run vultures-seed-01"
  std::vector<std::filesystem::path> inputs;
  std::vector<std::filesystem::path> outputs;
  std::function<void()> work;
};

// The rule above. A missing input makes a stage not done (its work then
// reads or writes that file: every reader names a missing one).
bool is_done(const Stage& stage);

// Runs `stage` unless it is done. True if it ran.
bool run_stage(const Stage& stage);

}  // namespace micro3d
