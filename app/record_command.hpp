#pragma once
// `micro3d record`: replays of chosen members of a run's front, with an index.

namespace CLI {
class App;
}

namespace micro3d {

void register_record_command(CLI::App& parent);

}  // namespace micro3d
