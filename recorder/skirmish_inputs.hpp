#pragma once
// Everything a skirmish is simulated from, as the texts it was read from:
// a replay carries these (Metadata::inputs) so that `replay verify` can run
// the same skirmish again, bit for bit, without the configs/ it came from.
#include <array>
#include <cstdint>
#include <string>

#include "loaders/sim_config.hpp"
#include "replays/replay.hpp"
#include "sim/skirmish_model.hpp"

namespace micro3d {

// Where a side's controller came from; its name is what replays store.
enum class ControllerKind { kChromosome, kParams, kBaseline };
const char* controller_kind_name(ControllerKind kind);
// The kind a replay names; throws InputError naming `file` for any other.
ControllerKind controller_kind_of(const std::string& name, const std::string& file);

struct ControllerSource {
  ControllerKind kind = ControllerKind::kBaseline;
  std::string text;   // a parameter file's contents
  std::string label;  // in words, for videos (replay::SideInfo::label)
};

// `label` says whose chromosome it is ("evolved member 83 (knee)"); empty
// when nothing more is known than that it is one.
ControllerSource chromosome_source(const std::string& bits, std::string label = "");
ControllerSource baseline_source(const SimConfig& config);  // "baseline AI"
// A parameter file as read from disk (throws InputError if unreadable),
// labelled by its file name.
ControllerSource params_source(const std::string& path);

// The two controllers `micro3d simulate` plays (and the Python module's
// simulate and Skirmish): the player's from `chromosome` (226 bits, or a
// block per type of the scenario's player side) or the parameter file
// `params`, the opponent's from the parameter file `opponent`, each the
// baseline when empty. Each is checked against `scenario`'s sides first, so
// that an error names its input ("--chromosome: ...", or the file), as
// InputError.
std::array<ControllerSource, kSideCount> skirmish_controllers(const SimConfig& config,
                                                              const ScenarioSpec& scenario,
                                                              const std::string& chromosome,
                                                              const std::string& params,
                                                              const std::string& opponent);

struct SkirmishSetup {
  std::string world_text, units_text, scenarios_text;
  int tick_limit = 0;  // 0: world.yaml's
  std::string scenario;
  std::uint64_t seed = 0;
  std::array<ControllerSource, kSideCount> controllers;
};

SkirmishSetup setup_from_config(const SimConfig& config, const std::string& scenario,
                                std::uint64_t seed, int tick_limit,
                                const std::array<ControllerSource, kSideCount>& controllers);

struct PreparedSkirmish {
  SkirmishModel model;
  ScenarioSpec scenario;
  std::uint64_t seed = 0;
};

// Parses every text; errors name `origin` and the input (e.g.
// "run.m3r:units.yaml:3:5: ..."), as InputError.
PreparedSkirmish prepare(const SkirmishSetup& setup, const std::string& origin);

// The replay metadata of a setup (program, scenario, seed, sides, inputs);
// the unit facts are added by the recorder.
replay::Metadata metadata_of(const SkirmishSetup& setup);
// The setup a replay was recorded from; throws InputError naming `file`
// when its inputs are missing.
SkirmishSetup setup_of(const replay::Metadata& meta, const std::string& file);

}  // namespace micro3d
