#pragma once
// `micro3d coevolve`: competitive co-evolution of both sides' micro in a run
// directory (docs/COEVOLUTION.md).
namespace CLI {
class App;
}

namespace micro3d {

void register_coevolve_command(CLI::App& parent);

}  // namespace micro3d
