#pragma once
// index.json: the list of replay files that `micro3d record` and `micro3d
// experiment paper` write and micro3d-render's reel reads, one writer and one
// reader for both ends. A replay says everything else of itself
// (replays/member_replay.hpp); the index adds only what no replay can tell:
// which side the front member played (both sides may be chromosomes) and
// the scenario's label among several placements of one scenario
// ("random-03").
//
//   {"format": "micro3d-replay-index", "version": 1, "title": "...",
//    "replays": [{"file": "vultures/knee_id69_....m3r", "member_side": "player",
//                 "scenario_label": "vulture-cloud"}, ...]}
//
// Files are relative to the index's folder.
#include <string>
#include <vector>

namespace micro3d::replay {

struct IndexedReplay {
  std::string file;
  int member_side = 0;         // 0: player, 1: opponent
  std::string scenario_label;  // "vulture-cloud", "random-03"
};

struct ReplayIndex {
  std::string title;  // the reel's title card
  std::vector<IndexedReplay> replays;
};

std::string replay_index_json(const ReplayIndex& index);
// Atomically (base/atomic_file.hpp); throws IoError.
void write_replay_index(const std::string& path, const ReplayIndex& index);

// `path`: an index file, or the folder holding index.json.
std::string replay_index_path(const std::string& path);
// Throws InputError ("FILE: cannot open file", "FILE: not a replay index: ...").
ReplayIndex read_replay_index(const std::string& path);

}  // namespace micro3d::replay
