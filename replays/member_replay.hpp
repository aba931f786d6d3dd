#pragma once
// What a replay of a front member says of itself, from its own metadata and
// summary: who played (the member's id, role and objectives over its run's
// training scenarios) and how this skirmish went for the member's side. The
// renderer's reel captions and the experiment's choice of videos read this,
// so neither needs anything but the replay (and the side its index names).
#include <cstdint>
#include <string>

#include "replays/replay.hpp"

namespace micro3d::replay {

// One side's two objectives in a skirmish: its damage dealt over the other
// side's starting hp, and 1 - its damage taken over its own starting hp.
// The simulator's objectives_of (sim/skirmish.hpp) with the replay's
// numbers; tests/recorder_outcome_test.cpp checks that the two agree.
struct SideResult {
  double damage_done = 0;
  double survival = 0;
};
SideResult side_result(const Summary& summary, int side);

struct MemberReplay {
  std::string path;
  bool has_member = false;  // the metadata's member block (absent: a replay of no front member)
  std::string role;         // "knee", "most-damage-done+most-survival", ...
  std::uint64_t member = 0;
  double member_damage_done = 0, member_survival = 0;  // over the run's training scenarios
  std::string scenario;                                // the metadata's scenario name
  int side = 0;                                        // the member's side
  SideResult result;                                   // this skirmish, for `side`
};

// `side` is the side the member played, which a replay cannot tell when
// both sides are chromosomes.
MemberReplay member_replay_of(const Metadata& meta, const Summary& summary, int side);
// Opens `path` for its metadata and summary only (no frames). Throws
// ReplayError for a damaged file.
MemberReplay read_member_replay(const std::string& path, int side);

// The behaviour label (replays/behaviour.hpp) of `side` in the replay at
// `path`, read whole.
std::string behaviour_label(const std::string& path, int side);

}  // namespace micro3d::replay
