#pragma once
// `micro3d sweep --design FILE --out DIR`: every cell of a factorial design
// over the model's readings as a resumable experiment, scored on the
// paper's claims (experiment/sweep_run.hpp, docs/SWEEP.md).

namespace CLI {
class App;
}

namespace micro3d {

void register_sweep_command(CLI::App& parent);

}  // namespace micro3d
