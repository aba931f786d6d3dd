#pragma once
// `micro3d replay info | verify | export`: reading replay files.

namespace CLI {
class App;
}

namespace micro3d {

void register_replay_command(CLI::App& parent);

}  // namespace micro3d
