#include "cluster/micro_recipe.hpp"

#include <stdexcept>

#include "loaders/controller_writer.hpp"

namespace micro3d::cluster {
namespace {

void put_sim(ByteWriter& out, const SimConfig& sim) {
  out.text(sim.dir);
  out.text(sim.world_text);
  out.text(sim.units_text);
  out.text(sim.scenarios_text);
  out.text(sim.baseline_text);
}

// As load_sim_config, from the texts instead of the files (names in
// messages are rank 0's paths).
SimConfig get_sim(ByteReader& in) {
  SimConfig c;
  c.dir = in.text();
  c.world_text = in.text();
  c.units_text = in.text();
  c.scenarios_text = in.text();
  c.baseline_text = in.text();
  c.world = parse_world(c.dir + "/world.yaml", c.world_text);
  c.units = parse_units(c.dir + "/units.yaml", c.units_text);
  c.scenarios = parse_scenarios(c.dir + "/scenarios.yaml", c.scenarios_text, c.units);
  c.baseline =
      parse_controller(c.dir + "/baseline.yaml", c.baseline_text, chromosome_reading(c.world));
  return c;
}

void put_ints(ByteWriter& out, const std::vector<int>& v) {
  out.u32(static_cast<std::uint32_t>(v.size()));
  for (int x : v) out.i32(x);
}

std::vector<int> get_ints(ByteReader& in) {
  std::vector<int> v(in.u32());
  for (int& x : v) x = in.i32();
  return v;
}

void put_scenarios(ByteWriter& out, const std::vector<ScenarioSpec>& scenarios) {
  out.u32(static_cast<std::uint32_t>(scenarios.size()));
  for (const auto& s : scenarios) out.text(s.name);
}

std::vector<ScenarioSpec> get_scenarios(ByteReader& in, const SimConfig& sim) {
  std::vector<ScenarioSpec> scenarios(in.u32());
  for (auto& s : scenarios) s = find_scenario(sim, in.text());
  return scenarios;
}

// What both recipes begin with: the configuration texts and the tick limit.
void put_model(ByteWriter& out, const SimConfig& sim, const SkirmishModel& model) {
  put_sim(out, sim);
  out.i32(model.world.tick_limit);
}

// Sets the model's world and unit types; returns the configuration.
SimConfig get_model(ByteReader& in, SkirmishModel& model) {
  SimConfig sim = get_sim(in);
  model.world = sim.world;
  model.world.tick_limit = in.i32();
  model.types = sim.units;
  return sim;
}

// And what they end with: how placements are drawn, and the threads.
template <class Spec>
void put_placement_rule(ByteWriter& out, const Spec& spec) {
  out.u64(spec.seed);
  out.u32(spec.redraw_placements ? 1 : 0);
}

template <class Spec>
void get_placement_rule(ByteReader& in, int threads, Spec& spec) {
  spec.seed = in.u64();
  spec.redraw_placements = in.u32() != 0;
  spec.threads = threads;
}

}  // namespace

std::vector<char> problem_recipe(const SimConfig& sim, const MicroProblemSpec& spec) {
  ByteWriter out;
  put_model(out, sim, spec.model);
  out.i32(spec.evolving_side);
  put_ints(out, spec.composition);
  put_scenarios(out, spec.scenarios);
  const int fixed = 1 - spec.evolving_side;
  put_ints(out, side_composition(spec.scenarios.at(0), fixed).types);
  out.text(side_controller_yaml(spec.model.controllers[fixed], spec.model.types));
  put_placement_rule(out, spec);
  return out.take();
}

MicroProblemSpec problem_from_recipe(ByteReader& in, int threads) {
  MicroProblemSpec spec;
  const SimConfig sim = get_model(in, spec.model);
  spec.evolving_side = in.i32();
  if (spec.evolving_side != kPlayer && spec.evolving_side != kOpponent)
    throw std::runtime_error("problem recipe: bad evolving side");
  spec.composition = get_ints(in);
  spec.scenarios = get_scenarios(in, sim);
  const int fixed = 1 - spec.evolving_side;
  const std::vector<int> fixed_types = get_ints(in);
  spec.model.controllers[fixed] =
      parse_side_controller("fixed controller (from rank 0)", in.text(), sim.units, fixed_types,
                            chromosome_reading(sim.world));
  spec.model.controllers[spec.evolving_side] = sim.baseline;  // replaced by each genome
  get_placement_rule(in, threads, spec);
  return spec;
}

std::vector<char> game_recipe(const SimConfig& sim, const MicroGameSpec& spec) {
  ByteWriter out;
  put_model(out, sim, spec.model);
  for (const auto& c : spec.composition) put_ints(out, c);
  put_scenarios(out, spec.scenarios);
  put_placement_rule(out, spec);
  return out.take();
}

MicroGameSpec game_from_recipe(ByteReader& in, int threads) {
  MicroGameSpec spec;
  const SimConfig sim = get_model(in, spec.model);
  for (auto& c : spec.composition) c = get_ints(in);
  spec.scenarios = get_scenarios(in, sim);
  get_placement_rule(in, threads, spec);
  return spec;
}

}  // namespace micro3d::cluster
