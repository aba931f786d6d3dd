#pragma once
// An evolution run of the experiment as a stage: DIR/runs/NAME, done when its
// last generation's files are written; otherwise started, or continued from
// its checkpoint (evolution's own resume, bit-identical).
#include <cstdint>
#include <filesystem>
#include <string>

#include "experiment/paper_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// "vultures-seed-01": the run of `side` with `seed`.
std::string run_name(const std::string& side, int seed);

// The run of `experiment_file` (of `generations` generations) with `seed`
// in `dir`, as `micro3d evolve --config FILE --out DIR --seed SEED` makes
// it, on `threads` threads; progress on stderr unless `quiet`. Any
// experiment's evolution runs are these stages.
Stage evolution_stage(const SimConfig& sim, int threads, bool quiet,
                      const std::filesystem::path& experiment_file, int generations,
                      std::uint64_t seed, const std::filesystem::path& dir);

// The paper's experiment: every run has the scale's number of generations.
Stage evolution_stage(const PaperContext& c, const std::filesystem::path& experiment_file,
                      std::uint64_t seed, const std::filesystem::path& dir);

}  // namespace micro3d
