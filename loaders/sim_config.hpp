#pragma once
// Loading the simulator's YAML configuration (configs/) into sim's types.
#include <span>
#include <string>
#include <vector>

#include "sim/chromosome.hpp"
#include "sim/controller.hpp"
#include "sim/scenario.hpp"
#include "sim/unit_type.hpp"
#include "sim/world.hpp"

namespace micro3d {

WorldSpec load_world(const std::string& path);
UnitCatalog load_units(const std::string& path);
std::vector<ScenarioSpec> load_scenarios(const std::string& path, const UnitCatalog& units);
// A parameter file: either `chromosome: <226 bits>` or explicit `target`,
// all 13 `fields` and `influence_map` (configs/baseline.yaml is one).
// A chromosome is read by `reading` (chromosome_reading of the world in
// use; the paper's by default).
ControllerParams load_controller(const std::string& path, const ChromosomeReading& reading = {});

// The same from text already read; `name` is the file named in messages.
WorldSpec parse_world(const std::string& name, const std::string& text);
UnitCatalog parse_units(const std::string& name, const std::string& text);
std::vector<ScenarioSpec> parse_scenarios(const std::string& name, const std::string& text,
                                          const UnitCatalog& units);
ControllerParams parse_controller(const std::string& name, const std::string& text,
                                  const ChromosomeReading& reading);
// A side's controller (docs/MODEL.md, "Mixed sides"): any form above (a
// chromosome may hold one 226-bit block per type of `composition`, in its
// order), or `types:` mapping unit-type names to such single blocks; every
// type of `composition` needs a block.
SideController parse_side_controller(const std::string& name, const std::string& text,
                                     const UnitCatalog& units, std::span<const int> composition,
                                     const ChromosomeReading& reading);

// The whole simulator configuration of a configs/ directory.
struct SimConfig {
  std::string dir;
  WorldSpec world;
  UnitCatalog units;
  std::vector<ScenarioSpec> scenarios;
  ControllerParams baseline;
  // The files' texts as read, so that a replay can carry its exact inputs.
  std::string world_text, units_text, scenarios_text, baseline_text;
};

SimConfig load_sim_config(const std::string& dir);

// The scenario called `name`; throws InputError listing the known names.
const ScenarioSpec& find_scenario(const SimConfig& config, const std::string& name);

// The configs/ directory to use: `explicit_dir` if given, else the
// MICRO3D_CONFIG_DIR environment variable, else the one compiled in.
std::string resolve_config_dir(const std::string& explicit_dir);

}  // namespace micro3d
