#pragma once
// A controller as a parameter file (the form load_controller reads), with
// every number in its shortest exact decimal: parse_controller of the text
// gives back the same bits.
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/controller.hpp"

namespace micro3d {

void emit_controller(YAML::Emitter& out, const ControllerParams& params);
std::string controller_yaml(const ControllerParams& params);

}  // namespace micro3d
