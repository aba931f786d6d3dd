#pragma once
// `micro3d coevolve-measures`: a co-evolution run's CIAO data and master
// tournament, by playing its champions against each other
// (docs/COEVOLUTION.md, "Progress measures").
namespace CLI {
class App;
}

namespace micro3d {

void register_coevolve_measures_command(CLI::App& parent);

}  // namespace micro3d
