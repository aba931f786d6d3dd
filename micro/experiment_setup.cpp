#include "micro/experiment_setup.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "base/digest.hpp"
#include "base/input_error.hpp"
#include "base/rng.hpp"
#include "base/yaml_reader.hpp"
#include "loaders/controller_writer.hpp"
#include "rundir/run_files.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
// FNV-1a over the simulator's configuration files: a changed unit or
// scenario definition is a different experiment.
std::string config_digest(const SimConfig& sim) {
  std::uint64_t h = kFnv1a64Offset;
  for (const std::string* text :
       {&sim.world_text, &sim.units_text, &sim.scenarios_text, &sim.baseline_text})
    h = fnv1a64(*text, h);
  return digest_hex(h);
}

const Individual& front_member(const std::vector<Individual>& front, const std::string& path,
                               const std::string& member) {
  if (front.empty()) throw InputError(path + ": the front is empty");
  const Individual* chosen = nullptr;
  auto better = [](const Individual& a, const Individual& b, int first) {
    const int second = 1 - first;
    if (a.objectives[first] != b.objectives[first])
      return a.objectives[first] > b.objectives[first];
    if (a.objectives[second] != b.objectives[second])
      return a.objectives[second] > b.objectives[second];
    return a.id < b.id;
  };
  if (member == "most-damage-done" || member == "most-survival") {
    const int first = member == "most-damage-done" ? 0 : 1;
    for (const auto& ind : front)
      if (!chosen || better(ind, *chosen, first)) chosen = &ind;
  } else {
    std::uint64_t id = 0;
    const auto r = std::from_chars(member.data(), member.data() + member.size(), id);
    if (r.ec != std::errc() || r.ptr != member.data() + member.size())
      throw InputError("front member '" + member +
                       "': expected an id, most-damage-done or most-survival");
    for (const auto& ind : front)
      if (ind.id == id) chosen = &ind;
    if (!chosen) throw InputError(path + ": no member with id " + member);
  }
  if (chosen->genome.empty() || chosen->genome.size() % kChromosomeBits != 0)
    throw InputError(path + ": member " + std::to_string(chosen->id) +
                     " is not a chromosome of 226-bit blocks");
  return *chosen;
}

Genome front_member_genome(const std::string& path, const std::string& member) {
  const std::vector<Individual> front = read_population_csv(path, {"damage_done", "survival"});
  return front_member(front, path, member).genome;
}

SideController front_member_controller(const std::string& path, const std::string& member,
                                       std::span<const int> composition,
                                       const ChromosomeReading& reading) {
  const Genome genome = front_member_genome(path, member);
  const bool one_block = genome.size() == static_cast<std::size_t>(kChromosomeBits);
  try {
    return decode_side(genome, one_block ? std::span<const int>{} : composition, reading);
  } catch (const InputError& e) {
    throw InputError(path + ": member " + member + ": " + e.what());
  }
}

namespace {

// "FVulture + FZealot", the types in a message.
std::string type_list(const std::vector<int>& types, const UnitCatalog& catalog) {
  std::string s;
  for (int t : types) {
    s += s.empty() ? "" : " + ";
    s += t >= 0 && t < static_cast<int>(catalog.size()) ? catalog[t].name : std::to_string(t);
  }
  return s.empty() ? "no units" : s;
}

}  // namespace

std::vector<ScenarioSpec> find_scenarios(const SimConfig& sim,
                                         const std::vector<std::string>& names,
                                         const std::string& where) {
  std::vector<ScenarioSpec> scenarios;
  for (const auto& name : names) {
    try {
      scenarios.push_back(find_scenario(sim, name));
    } catch (const InputError& err) {
      throw InputError(where + ": " + err.what());
    }
  }
  return scenarios;
}

std::vector<int> evolving_composition(const std::vector<ScenarioSpec>& scenarios, int side,
                                      const UnitCatalog& catalog, const std::string& where) {
  std::vector<int> composition;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const std::vector<int> types = side_composition(scenarios[k], side).types;
    if (k == 0) composition = types;
    if (types != composition)
      throw InputError(where + ": scenario '" + scenarios[k].name + "' gives the " +
                       (side == kPlayer ? "player" : "opponent") + " side the unit types " +
                       type_list(types, catalog) + ", scenario '" + scenarios[0].name + "' " +
                       type_list(composition, catalog) +
                       " (one chromosome layout needs one composition)");
  }
  return composition;
}

int experiment_genome_bits(const SimConfig& sim, const ExperimentSpec& e) {
  const std::string where = e.file + ": experiment.scenarios";
  const auto types = evolving_composition(find_scenarios(sim, e.scenarios, where), e.evolving_side,
                                          sim.units, where);
  return chromosome_bits(std::max<int>(1, static_cast<int>(types.size())));
}

MicroProblemSpec make_problem_spec(const SimConfig& sim, const ExperimentSpec& e,
                                   std::uint64_t seed, int threads) {
  MicroProblemSpec spec;
  spec.model.world = sim.world;
  if (e.tick_limit > 0) spec.model.world.tick_limit = e.tick_limit;
  spec.model.types = sim.units;
  spec.evolving_side = e.evolving_side;
  const int fixed_side = 1 - e.evolving_side;
  const std::string where = e.file + ": experiment.scenarios";
  spec.scenarios = find_scenarios(sim, e.scenarios, where);
  spec.composition = evolving_composition(spec.scenarios, e.evolving_side, sim.units, where);
  const std::vector<int> fixed_types =
      evolving_composition(spec.scenarios, fixed_side, sim.units, where);
  SideController fixed = sim.baseline;
  switch (e.fixed.kind) {
    case FixedController::Kind::kBaseline:
      break;
    case FixedController::Kind::kParams:
      fixed = parse_side_controller(e.fixed.path, read_text_file(e.fixed.path), sim.units,
                                    fixed_types, chromosome_reading(sim.world));
      break;
    case FixedController::Kind::kChromosome:
      try {
        const std::vector<std::uint8_t> bits = parse_chromosome_blocks(e.fixed.bits);
        const bool one_block = bits.size() == static_cast<std::size_t>(kChromosomeBits);
        fixed = decode_side(bits, one_block ? std::span<const int>{} : fixed_types,
                            chromosome_reading(sim.world));
      } catch (const InputError& err) {
        throw InputError(e.file + ": experiment.fixed_controller.chromosome: " + err.what());
      }
      break;
    case FixedController::Kind::kFront:
      fixed = front_member_controller(e.fixed.path, e.fixed.member, fixed_types,
                                      chromosome_reading(sim.world));
      break;
  }
  spec.model.controllers[fixed_side] = fixed;
  spec.model.controllers[e.evolving_side] = sim.baseline;  // replaced by each genome
  spec.seed = e.placements == Placements::kShared ? e.placement_seed : seed;
  spec.redraw_placements = e.placements == Placements::kEveryGeneration;
  spec.threads = threads;
  return spec;
}

MicroProblemSpec evaluation_problem_spec(const SimConfig& sim, const ExperimentSpec& e,
                                         int random_scenarios, std::uint64_t seed, int threads) {
  if (random_scenarios == 0) return make_problem_spec(sim, e, seed, threads);
  ExperimentSpec random = e;
  random.scenarios.assign(random_scenarios, "random");
  random.placements = Placements::kOnce;
  return make_problem_spec(sim, random, seed, threads);
}

int evaluation_scenario_count(const std::string& spec) {
  if (spec == "training") return 0;
  if (spec.rfind("random:", 0) == 0) {
    const std::string n = spec.substr(7);
    if (!n.empty() && n.size() <= 6 &&
        std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        std::stoi(n) >= 1)
      return std::stoi(n);
  }
  throw InputError("--scenarios '" + spec +
                   "': expected training or random:N (N from 1 to 999999)");
}

void check_genome_lengths(const std::vector<Genome>& genomes, int bits, const std::string& what) {
  for (std::size_t k = 0; k < genomes.size(); ++k) {
    if (static_cast<int>(genomes[k].size()) != bits)
      throw InputError(what + ": chromosome " + std::to_string(k + 1) + " has " +
                       std::to_string(genomes[k].size()) + " bits; the experiment's have " +
                       std::to_string(bits));
  }
}

void replace_fixed_controller(ExperimentSpec& e, const std::string& opponent,
                              const std::string& member) {
  if (opponent.empty()) return;
  if (member.empty()) {
    e.fixed = {FixedController::Kind::kParams, opponent, "", "", ""};
    return;
  }
  const std::string front = std::filesystem::is_directory(opponent)
                                ? (std::filesystem::path(opponent) / "front.csv").string()
                                : opponent;
  e.fixed = {FixedController::Kind::kFront, front, member, "", ""};
}

std::vector<Genome> random_genomes(int count, int bits, std::uint64_t seed) {
  // The generator of evolution_run.cpp's algorithm_seed and Nsga2::initialize.
  Rng rng(derive_seed(seed, 1));
  std::vector<Genome> genomes(count, Genome(bits));
  for (auto& g : genomes)
    for (auto& bit : g) bit = static_cast<std::uint8_t>(rng.next() >> 63);
  return genomes;
}

std::string effective_config_yaml(const SimConfig& sim, const ExperimentSpec& e,
                                  const MicroProblemSpec& problem) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "experiment" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << e.name;
  out << YAML::Key << "evolving_side" << YAML::Value
      << (e.evolving_side == 0 ? "player" : "opponent");
  out << YAML::Key << "scenarios" << YAML::Value << YAML::Flow << e.scenarios;
  out << YAML::Key << "placements" << YAML::Value << placements_name(e.placements);
  if (e.placements == Placements::kShared)
    out << YAML::Key << "placement_seed" << YAML::Value << e.placement_seed;
  out << YAML::Key << "tick_limit" << YAML::Value << problem.model.world.tick_limit;
  out << YAML::Key << "fixed_controller" << YAML::Value;
  emit_side_controller(out, problem.model.controllers[1 - e.evolving_side], sim.units);
  out << YAML::EndMap;
  out << YAML::Key << "ga" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "population" << YAML::Value << e.population;
  out << YAML::Key << "crossover_probability" << YAML::Value
      << exact_decimal(e.crossover_probability);
  out << YAML::Key << "mutation_probability" << YAML::Value
      << exact_decimal(e.mutation_probability);
  out << YAML::EndMap;
  out << YAML::Key << "simulator" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "config_digest" << YAML::Value << config_digest(sim);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace micro3d
