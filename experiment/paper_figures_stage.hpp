#pragma once
// The figures (SVG and PNG, report/), drawn from the files the earlier
// stages wrote, as `micro3d plot` would draw them: the front evolution of
// the first vulture run and of the zealot run, the unions, the random
// chromosomes and R0 / R_last.
#include <filesystem>

#include "experiment/paper_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

Stage figures_stage(const PaperContext& c, const std::filesystem::path& first_run,
                    const std::filesystem::path& zealot_run);

}  // namespace micro3d
