#include "micro/coevolution_setup.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "micro/experiment_setup.hpp"

namespace micro3d {

MicroGameSpec make_game_spec(const SimConfig& sim, const CoevolutionSpec& c, std::uint64_t seed,
                             int threads) {
  MicroGameSpec g;
  g.model.world = sim.world;
  if (c.tick_limit > 0) g.model.world.tick_limit = c.tick_limit;
  g.model.types = sim.units;
  const std::string where = c.file + ": coevolution.scenarios";
  g.scenarios = find_scenarios(sim, c.scenarios, where);
  if (g.scenarios.empty()) throw InputError(where + ": no training scenarios");
  for (int side = 0; side < kSideCount; ++side) {
    g.composition[side] = evolving_composition(g.scenarios, side, sim.units, where);
    if (g.composition[side].empty())
      throw InputError(where + ": scenario '" + g.scenarios.front().name +
                       "' has no units on side " + std::to_string(side));
  }
  g.seed = c.placements == Placements::kShared ? c.placement_seed : seed;
  g.redraw_placements = c.placements == Placements::kEveryGeneration;
  g.threads = threads;
  return g;
}

namespace {

// The file's words (loaders) onto the engine's choices (nsga2).
Sampling engine_sampling(OpponentSampling s) {
  switch (s) {
    case OpponentSampling::kShared:
      return Sampling::kShared;
    case OpponentSampling::kRandom:
      return Sampling::kRandom;
  }
  throw std::logic_error("unknown opponent sampling");
}

HallOfFameChoice engine_hall_of_fame_choice(HallOfFameDraw d) {
  switch (d) {
    case HallOfFameDraw::kUniform:
      return HallOfFameChoice::kUniform;
    case HallOfFameDraw::kLatest:
      return HallOfFameChoice::kLatest;
  }
  throw std::logic_error("unknown hall-of-fame draw");
}

}  // namespace

CoevolutionSettings coevolution_settings(const CoevolutionSpec& c) {
  CoevolutionSettings s;
  for (int k = 0; k < kGameSides; ++k) {
    s.ga[k].population = c.sides[k].population;
    s.ga[k].crossover_probability = c.sides[k].crossover_probability;
    s.ga[k].mutation_probability = c.sides[k].mutation_probability;
    s.ga[k].cache = false;
  }
  s.sample = c.sample;
  s.sampling = engine_sampling(c.sampling);
  s.hall_of_fame = c.hall_of_fame;
  s.hall_of_fame_choice = engine_hall_of_fame_choice(c.hall_of_fame_choice);
  return s;
}

std::string coevolution_config_yaml(const SimConfig& sim, const CoevolutionSpec& c,
                                    const MicroGameSpec& game) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "coevolution" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << c.name;
  out << YAML::Key << "scenarios" << YAML::Value << YAML::Flow << c.scenarios;
  out << YAML::Key << "placements" << YAML::Value << placements_name(c.placements);
  if (c.placements == Placements::kShared)
    out << YAML::Key << "placement_seed" << YAML::Value << c.placement_seed;
  out << YAML::Key << "tick_limit" << YAML::Value << game.model.world.tick_limit;
  out << YAML::Key << "compositions" << YAML::Value << YAML::BeginMap;
  for (int side = 0; side < kSideCount; ++side) {
    std::vector<std::string> types;
    for (int t : game.composition[side]) types.push_back(sim.units[t].name);
    out << YAML::Key << (side == kPlayer ? "player" : "opponent") << YAML::Value << YAML::Flow
        << types;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "opponents" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sample" << YAML::Value << c.sample;
  out << YAML::Key << "sampling" << YAML::Value
      << std::string(name_of(kOpponentSamplingNames, c.sampling));
  out << YAML::Key << "hall_of_fame" << YAML::Value << c.hall_of_fame;
  out << YAML::Key << "hall_of_fame_choice" << YAML::Value
      << std::string(name_of(kHallOfFameDrawNames, c.hall_of_fame_choice));
  out << YAML::EndMap;
  out << YAML::Key << "populations" << YAML::Value << YAML::BeginMap;
  for (int side = 0; side < kSideCount; ++side) {
    out << YAML::Key << (side == kPlayer ? "player" : "opponent") << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "population" << YAML::Value << c.sides[side].population;
    out << YAML::Key << "crossover_probability" << YAML::Value
        << exact_decimal(c.sides[side].crossover_probability);
    out << YAML::Key << "mutation_probability" << YAML::Value
        << exact_decimal(c.sides[side].mutation_probability);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "simulator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "config_digest" << YAML::Value << config_digest(sim);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace micro3d
