#pragma once
// A ghost comparison (`micro3d-render compare --overlay A B`): two members
// of a front on the same scenario and seed in one scene. Side by side, two
// skirmishes that start alike are two small tiles; overlaid, the moment
// their units part ways is where the members differ.
//
// What it shows: the first replay whole (both sides, its shots and deaths),
// and the member side's units of the second on top of it, translucent (the
// style's ghost_alpha), dying where they died. The second's opponents are
// not drawn (they are the first's at the start, then their own skirmish's),
// nor its shots, which aim at those opponents. The member side is the
// first's member's (0 without a member block): the vultures of a vulture
// run, the zealots of a zealot run.
//
// The merged replay lists the first's units, then the second's member
// side's: a replay in memory only (never written), so the file format's
// "side 0 first" order does not bind it, and the ghosts come last so that
// each mesh's instances draw them over the solid units.
#include <string>

#include "replays/replay.hpp"

namespace micro3d::render {

struct GhostOverlay {
  replay::Replay merged;  // the first's units, then the second's member side's
  replay::Replay host;    // the first as read: the HUD's counts, names and behaviour
  int ghost_first = 0;    // the second's units in `merged`: [ghost_first, + ghost_count)
  int ghost_count = 0;
  std::string ghost_title;  // the second, as the HUD names it: "member 12 (most damage)"
};

// Throws BadInput, one line naming both files, when the two are not the same
// skirmish set-up: another scenario, seed, tick length, unit count of a
// side, or member side.
GhostOverlay ghost_overlay(replay::Replay first, const std::string& first_name,
                           const replay::Replay& second, const std::string& second_name);

}  // namespace micro3d::render
