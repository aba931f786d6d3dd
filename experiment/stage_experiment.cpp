#include "experiment/stage_experiment.hpp"

#include <cstdio>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {

std::string stage_experiment_yaml(const ExperimentSpec& base, const std::string& name,
                                  const std::string& description, int evolving_side,
                                  const Individual& opponent, const std::string& label) {
  if (opponent.genome.empty() || opponent.genome.size() % kChromosomeBits != 0)
    throw InputError("member " + std::to_string(opponent.id) + " is not a chromosome of " +
                     std::to_string(kChromosomeBits) + "-bit blocks");
  std::string bits;
  for (auto bit : opponent.genome) bits += bit ? '1' : '0';
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "experiment" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << name;
  y << YAML::Key << "description" << YAML::Value << description;
  y << YAML::Key << "evolving_side" << YAML::Value << (evolving_side == 0 ? "player" : "opponent");
  y << YAML::Key << "scenarios" << YAML::Value << YAML::Flow << base.scenarios;
  y << YAML::Key << "fixed_controller" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "chromosome" << YAML::Value << YAML::DoubleQuoted << bits << YAML::Key << "label"
    << YAML::Value << label << YAML::EndMap;
  y << YAML::Key << "placements" << YAML::Value << placements_name(base.placements);
  if (base.placements == Placements::kShared)
    y << YAML::Key << "placement_seed" << YAML::Value << base.placement_seed;
  if (base.tick_limit > 0) y << YAML::Key << "tick_limit" << YAML::Value << base.tick_limit;
  y << YAML::EndMap;
  // Probabilities as exact decimals: they read back to the same doubles.
  y << YAML::Key << "ga" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "population" << YAML::Value << base.population;
  y << YAML::Key << "generations" << YAML::Value << base.generations;
  y << YAML::Key << "crossover_probability" << YAML::Value
    << exact_decimal(base.crossover_probability);
  y << YAML::Key << "mutation_probability" << YAML::Value
    << exact_decimal(base.mutation_probability);
  y << YAML::EndMap << YAML::EndMap;
  if (!y.good()) throw std::runtime_error("yaml-cpp: " + y.GetLastError());
  return std::string(y.c_str()) + "\n";
}

std::string member_text(const Individual& m, const std::string& front) {
  char objectives[96];
  std::snprintf(objectives, sizeof objectives, "its damage done %.3f, survival %.3f",
                m.objectives[0], m.objectives[1]);
  return "member " + std::to_string(m.id) + " of " + front + " (" + objectives + ")";
}

std::string member_label(const Individual& m, const std::filesystem::path& front) {
  return "member " + std::to_string(m.id) + " of " + front.parent_path().filename().string();
}

}  // namespace micro3d
