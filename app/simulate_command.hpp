#pragma once
// `micro3d simulate`: one skirmish, its outcome on stdout.
namespace CLI {
class App;
}

namespace micro3d {

void register_simulate_command(CLI::App& parent);

}  // namespace micro3d
