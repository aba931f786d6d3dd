// micro3d.Config and micro3d.decode: the configuration as load_sim_config
// reads it for every command, and chromosomes as the simulator decodes them.
#include <pybind11/stl.h>

#include "base/input_error.hpp"
#include "python/py_common.hpp"
#include "sim/chromosome.hpp"

namespace micro3d::python {
namespace {

py::dict unit_type_dict(const UnitType& t) {
  py::dict d;
  d["name"] = t.name;
  d["max_hp"] = t.max_hp;
  d["max_speed"] = t.max_speed;
  d["acceleration"] = t.acceleration;
  d["turn_rate"] = t.turn_rate;
  d["climb_rate"] = t.climb_rate;
  d["damage_per_hit"] = t.damage_per_hit;
  d["hits_per_attack"] = t.hits_per_attack;
  d["weapon_range"] = t.weapon_range;
  d["weapon_cooldown"] = t.weapon_cooldown;
  d["armor"] = t.armor;
  return d;
}

// {"player": {"FVulture": 5}, "opponent": {"FZealot": 25}}: each side's
// unit types in the order a chromosome's blocks follow them.
py::dict composition_dict(const SimConfig& sim, const std::string& scenario) {
  const ScenarioSpec& sc = find_scenario(sim, scenario);
  py::dict sides;
  const char* names[kSideCount] = {"player", "opponent"};
  for (int side = 0; side < kSideCount; ++side) {
    const SideComposition c = side_composition(sc, side);
    py::dict types;
    for (std::size_t k = 0; k < c.types.size(); ++k)
      types[py::str(sim.units[c.types[k]].name)] = c.counts[k];
    sides[names[side]] = types;
  }
  return sides;
}

py::dict params_dict(const ControllerParams& p) {
  py::dict fields;
  for (int f = 0; f < kFieldCount; ++f)
    fields[py::str(std::string(kFieldNames[f]))] = py::make_tuple(p.fields[f].c, p.fields[f].e);
  py::dict im;
  im["radius"] = p.im.radius;
  im["falloff"] = p.im.falloff;
  im["w_health"] = p.im.w_health;
  im["w_cooldown"] = p.im.w_cooldown;
  im["w_const"] = p.im.w_const;
  py::dict d;
  d["target"] = std::string(target_rule_name(p.target));
  d["fields"] = fields;
  d["influence_map"] = im;
  return d;
}

// One block: a dict; several (a mixed side's): a list of dicts, in order.
py::object decode_chromosome(const py::handle& chromosome, const py::handle& config) {
  const std::vector<std::uint8_t> bits =
      parse_chromosome_blocks(chromosome_text(chromosome, "chromosome"));
  const ChromosomeReading reading = chromosome_reading(config_of(config)->world);
  // decode_side splits the blocks; the type indices only label them here.
  std::vector<int> labels(bits.size() / kChromosomeBits);
  for (std::size_t k = 0; k < labels.size(); ++k) labels[k] = static_cast<int>(k);
  const SideController side = decode_side(bits, labels, reading);
  py::list blocks;
  for (const TypeBlock& b : side.blocks) blocks.append(params_dict(b.params));
  if (blocks.size() == 1) return blocks[0];
  return blocks;
}

}  // namespace

void add_config(py::module_& m) {
  py::class_<Config>(m, "Config",
                     "A configs/ directory (world.yaml, units.yaml, scenarios.yaml, "
                     "baseline.yaml), loaded as every micro3d command loads it.")
      .def(py::init([](const py::object& dir) {
             return Config{load_config(optional_path(dir, "dir"))};
           }),
           py::arg("dir") = py::none(),
           "dir: a configs/ directory or a profile (e.g. configs/paper-words); default "
           "$MICRO3D_CONFIG_DIR, else the source tree's configs/. A broken file raises "
           "micro3d.InputError naming its file, line and key.")
      .def_property_readonly(
          "dir", [](const Config& c) { return c.sim->dir; }, "The directory read")
      .def_property_readonly(
          "scenarios",
          [](const Config& c) {
            std::vector<std::string> names;
            for (const ScenarioSpec& s : c.sim->scenarios) names.push_back(s.name);
            return names;
          },
          "Scenario names, in scenarios.yaml's order")
      .def_property_readonly(
          "unit_types",
          [](const Config& c) {
            py::list types;
            for (const UnitType& t : c.sim->units) types.append(unit_type_dict(t));
            return types;
          },
          "Unit types (units.yaml) as dicts, in catalog order (a unit's type index)")
      .def_property_readonly(
          "dt", [](const Config& c) { return c.sim->world.dt; }, "Seconds per tick")
      .def_property_readonly(
          "tick_limit", [](const Config& c) { return c.sim->world.tick_limit; },
          "world.yaml's tick limit")
      .def(
          "composition",
          [](const Config& c, const std::string& scenario) {
            return composition_dict(*c.sim, scenario);
          },
          py::arg("scenario"),
          "Each side's unit types and counts in `scenario`, in the order of a mixed side's "
          "chromosome blocks")
      .def("__repr__", [](const Config& c) { return "micro3d.Config('" + c.sim->dir + "')"; });

  m.def("decode", &decode_chromosome, py::arg("chromosome"), py::arg("config") = py::none(),
        "Decode a chromosome (a 0/1 string or a NumPy 0/1 array of 226 bits, or 226 per unit "
        "type) as the simulator does, under the configuration's chromosome reading: "
        "{'target', 'fields': {name: (c, e)} for the 13 fields, 'influence_map': {'radius', "
        "'falloff', 'w_health', 'w_cooldown', 'w_const'}}; a list of such dicts for several "
        "blocks.");
}

}  // namespace micro3d::python
