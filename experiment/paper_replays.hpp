#pragma once
// The replays of the front members: P_last's extremes and knee, recorded
// with seed 1's run (its configuration, placements and fixed zealots, which
// P_last played in either chain), into DIR/replays/vultures/; the zealot
// run's extremes into DIR/replays/zealots/; each folder with the index.json
// of `micro3d record`, and DIR/replays/index.json listing them all.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/paper_context.hpp"
#include "experiment/stage.hpp"
#include "replays/replay_index.hpp"

namespace micro3d {

// The groups of replays, folders of DIR/replays, in order.
const std::vector<std::string>& replay_groups();

// The reel's title: "micro3d paper experiment (quick scale)".
std::string experiment_title(const PaperContext& c);

// The replays of every group (files relative to DIR/replays), or of those
// files of them in `only` when it is not empty; read from the groups'
// indexes.
replay::ReplayIndex combined_index(const PaperContext& c, const std::vector<std::string>& only);

Stage replays_stage(const PaperContext& c, const std::filesystem::path& zealot_run);

}  // namespace micro3d
