#pragma once
// The renderer tests' hand-built skirmish: one FVulture (side 0, a parameter
// file) and one FZealot (side 1, the baseline), at 10 Hz, both alive
// throughout at full health. Each test moves them its own way.
#include <functional>
#include <string>

#include <Eigen/Core>

#include "replays/replay.hpp"

namespace micro3d::test {

// `seconds` of game time in a world from the origin to `world_max`;
// `place(t, frame)` sets the units' positions, headings and velocities at
// tick t (the frame comes zeroed, its tick, health and life set).
replay::Replay two_unit_replay(const std::string& scenario, double seconds,
                               const Eigen::Vector3d& world_max,
                               const std::function<void(int, replay::Frame&)>& place);

}  // namespace micro3d::test
