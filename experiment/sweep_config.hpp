#pragma once
// A sweep cell's configuration directory: a copy of the base configuration
// (loaders/config_files.hpp) with the cell's levels' edits applied, each edited file written
// back as plain YAML. The copy is what the cell's experiment reads and is
// kept beside it, so a cell states exactly what it ran.
#include <string>
#include <vector>

#include "experiment/sweep_design.hpp"
#include "loaders/config_files.hpp"

namespace micro3d {

// Applies `edits` in order. Every key above the last must exist; the last
// may be new (added) or, with a null value, removed. A missing file or key
// throws InputError naming the edit's place in the design file.
void apply_config_edits(ConfigFiles& files, const std::vector<ConfigEdit>& edits);

// The files of `cell` of `design`: the base with every factor's level's edits.
ConfigFiles cell_config(const SweepDesign& design, int cell, const ConfigFiles& base);

}  // namespace micro3d
