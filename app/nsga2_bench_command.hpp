#pragma once
// `micro3d nsga2-bench`: NSGA-II on the binary ZDT problems, the final front as CSV.
namespace CLI {
class App;
}

namespace micro3d {

void register_nsga2_bench_command(CLI::App& parent);

}  // namespace micro3d
