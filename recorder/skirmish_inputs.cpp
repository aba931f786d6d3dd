#include "recorder/skirmish_inputs.hpp"

#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"

#include <array>
#include <filesystem>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

constexpr const char* kSideNames[kSideCount] = {"player", "opponent"};

std::string controller_input_name(int side) {
  return std::string(kSideNames[side]) + ".yaml";
}

constexpr std::array<std::pair<ControllerKind, const char*>, 3> kKindNames = {{
    {ControllerKind::kChromosome, "chromosome"},
    {ControllerKind::kParams, "params"},
    {ControllerKind::kBaseline, "baseline"},
}};

}  // namespace

const char* controller_kind_name(ControllerKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "baseline";  // unreachable: every enumerator is named above
}

ControllerKind controller_kind_of(const std::string& name, const std::string& file) {
  for (const auto& [k, n] : kKindNames)
    if (name == n) return k;
  throw InputError(file + ": unknown controller kind '" + name +
                   "' (expected chromosome, params or baseline)");
}

ControllerSource chromosome_source(const std::string& bits, std::string label) {
  return {ControllerKind::kChromosome, "chromosome: " + bits + "\n", std::move(label)};
}

ControllerSource baseline_source(const SimConfig& config) {
  return {ControllerKind::kBaseline, config.baseline_text, "baseline AI"};
}

ControllerSource params_source(const std::string& path) {
  return {ControllerKind::kParams, read_text_file(path),
          std::filesystem::path(path).filename().string()};
}

std::array<ControllerSource, kSideCount> skirmish_controllers(const SimConfig& config,
                                                              const ScenarioSpec& scenario,
                                                              const std::string& chromosome,
                                                              const std::string& params,
                                                              const std::string& opponent) {
  // Each controller is read here first so that its errors name its file.
  auto check = [&](const std::string& name, const ControllerSource& source, int side) {
    parse_side_controller(name, source.text, config.units, side_composition(scenario, side).types,
                          chromosome_reading(config.world));
  };
  std::array<ControllerSource, kSideCount> sources{baseline_source(config),
                                                   baseline_source(config)};
  if (!chromosome.empty()) {
    try {
      const std::vector<std::uint8_t> bits = parse_chromosome_blocks(chromosome);
      const bool one_block = bits.size() == static_cast<std::size_t>(kChromosomeBits);
      const std::vector<int> types = side_composition(scenario, kPlayer).types;
      decode_side(bits, one_block ? std::span<const int>{} : std::span<const int>(types),
                  chromosome_reading(config.world));
    } catch (const InputError& e) {
      std::string_view message = e.what();
      if (message.starts_with("chromosome: ")) message.remove_prefix(12);
      throw InputError("--chromosome: " + std::string(message));
    }
    sources[kPlayer] = chromosome_source(chromosome);
  }
  if (!params.empty()) {
    sources[kPlayer] = params_source(params);
    check(params, sources[kPlayer], kPlayer);
  }
  if (!opponent.empty()) {
    sources[kOpponent] = params_source(opponent);
    check(opponent, sources[kOpponent], kOpponent);
  }
  return sources;
}

SkirmishSetup setup_from_config(const SimConfig& config, const std::string& scenario,
                                std::uint64_t seed, int tick_limit,
                                const std::array<ControllerSource, kSideCount>& controllers) {
  SkirmishSetup s;
  s.world_text = config.world_text;
  s.units_text = config.units_text;
  s.scenarios_text = config.scenarios_text;
  s.tick_limit = tick_limit;
  s.scenario = scenario;
  s.seed = seed;
  s.controllers = controllers;
  return s;
}

PreparedSkirmish prepare(const SkirmishSetup& setup, const std::string& origin) {
  PreparedSkirmish p;
  p.model.world = parse_world(origin + ":world.yaml", setup.world_text);
  if (setup.tick_limit > 0) p.model.world.tick_limit = setup.tick_limit;
  p.model.types = parse_units(origin + ":units.yaml", setup.units_text);
  SimConfig scenarios;
  scenarios.dir = origin;
  scenarios.scenarios =
      parse_scenarios(origin + ":scenarios.yaml", setup.scenarios_text, p.model.types);
  p.scenario = find_scenario(scenarios, setup.scenario);
  p.seed = setup.seed;
  for (int side = 0; side < kSideCount; ++side) {
    const SideComposition composition = side_composition(p.scenario, side);
    p.model.controllers[side] = parse_side_controller(
        origin + ":" + controller_input_name(side), setup.controllers[side].text, p.model.types,
        composition.types, chromosome_reading(p.model.world));
  }
  return p;
}

replay::Metadata metadata_of(const SkirmishSetup& setup) {
  replay::Metadata m;
  m.program = "micro3d " MICRO3D_VERSION;
  m.scenario = setup.scenario;
  m.seed = setup.seed;
  for (int side = 0; side < kSideCount; ++side)
    m.sides[side] = {kSideNames[side], controller_kind_name(setup.controllers[side].kind),
                     setup.controllers[side].text, setup.controllers[side].label};
  m.inputs = {{"world.yaml", setup.world_text},
              {"units.yaml", setup.units_text},
              {"scenarios.yaml", setup.scenarios_text}};
  return m;
}

SkirmishSetup setup_of(const replay::Metadata& meta, const std::string& file) {
  auto input = [&](const std::string& name) -> const std::string& {
    for (const auto& [n, text] : meta.inputs)
      if (n == name) return text;
    throw InputError(file + ": the replay does not carry its input '" + name +
                     "', so it cannot be simulated again");
  };
  SkirmishSetup s;
  s.world_text = input("world.yaml");
  s.units_text = input("units.yaml");
  s.scenarios_text = input("scenarios.yaml");
  s.tick_limit = meta.tick_limit;
  s.scenario = meta.scenario;
  s.seed = meta.seed;
  for (int side = 0; side < kSideCount; ++side)
    s.controllers[side] = {controller_kind_of(meta.sides[side].controller, file),
                           meta.sides[side].controller_text, meta.sides[side].label};
  return s;
}

}  // namespace micro3d
