#pragma once
// `micro3d experiment paper`: the paper's experiments, figures and report.

namespace CLI {
class App;
}

namespace micro3d {

void register_experiment_command(CLI::App& parent);

}  // namespace micro3d
