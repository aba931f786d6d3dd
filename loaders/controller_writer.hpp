#pragma once
// A controller as a parameter file (the form load_controller reads), with
// every number in its shortest exact decimal: parse_controller of the text
// gives back the same bits.
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/controller.hpp"
#include "sim/unit_type.hpp"

namespace micro3d {

void emit_controller(YAML::Emitter& out, const ControllerParams& params);
std::string controller_yaml(const ControllerParams& params);
// A side's controller: a single block for every type as emit_controller
// does, otherwise `types:` mapping each type's name to its block (the form
// parse_controller reads back).
void emit_side_controller(YAML::Emitter& out, const SideController& side, const UnitCatalog& units);
std::string side_controller_yaml(const SideController& side, const UnitCatalog& units);

}  // namespace micro3d
