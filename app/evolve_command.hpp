#pragma once
// `micro3d evolve`: an NSGA-II run of the micro problem in a run directory.
namespace CLI {
class App;
}

namespace micro3d {

void register_evolve_command(CLI::App& parent);

}  // namespace micro3d
