#include "loaders/sim_config.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"
#include "loaders/sim_names.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {
namespace {

constexpr double kHuge = 1e9;

// world.yaml's motion: section (docs/MODEL.md, "Movement").
MotionRules parse_motion(MapReader m, const WorldSpec& world) {
  MotionRules r;
  r.speed_law = m.choice("speed_law", kSpeedLawNames);
  r.speed_regain = m.number("speed_regain", 1, 1000);
  r.turn_law = m.choice("turn_law", kTurnLawNames);
  r.vertical_law = m.choice("vertical_law", kVerticalLawNames);
  r.altitude_gain = m.number("altitude_gain", 0, kHuge);
  // The keys below are optional: absent in files written before they
  // existed, they give the earlier behaviour.
  r.altitude_aim_floor = world.min.z();
  if (m.has("altitude_aim_floor")) {
    r.altitude_aim_floor = m.number("altitude_aim_floor", world.min.z(), world.max.z());
  }
  if (m.has("altitude_clamp")) {
    r.altitude_clamp = m.choice("altitude_clamp", kAltitudeClampNames);
  }
  if (m.has("arrival")) {
    r.arrival = m.choice("arrival", kArrivalNames);
  }
  if (m.has("arrival_radius")) r.arrival_radius = m.number("arrival_radius", 0, kHuge);
  if (r.arrival == MotionRules::Arrival::kCoast && !m.has("arrival_radius"))
    m.fail("arrival", "coast needs arrival_radius");
  m.finish();
  return r;
}

// world.yaml's optional chromosome: section (absent: the paper's decoder).
ChromosomeDecoder parse_decoder(MapReader& root) {
  if (!root.has("chromosome")) return ChromosomeDecoder::kPaper;
  MapReader c = root.map("chromosome");
  const ChromosomeDecoder d = c.choice("decoder", kDecoderNames);
  c.finish();
  return d;
}

}  // namespace

WorldSpec parse_world(const std::string& path, const std::string& text) {
  MapReader root(path, parse_yaml(path, text), "");
  WorldSpec w;
  {
    MapReader world = root.map("world");
    w.min = world.vector3("min");
    w.max = world.vector3("max");
    for (int a = 0; a < 3; ++a)
      if (!(w.max[a] > w.min[a])) world.fail("max", "must exceed min on every axis");
    w.dt = world.number("dt", 1e-4, 10);
    w.tick_limit = world.integer("tick_limit", 1, 100000000);
    world.finish();
  }
  {
    MapReader im = root.map("influence_map");
    w.im_cell_size = im.number("cell_size", 1e-3, kHuge);
    w.im_rebuild_interval = im.integer("rebuild_interval", 1, 1000000);
    w.im_ownership = im.choice("ownership", kOwnershipNames);
    // Optional (absent in files written before they existed: the earlier
    // behaviour, a rebuild at tick 0 and centroid ties).
    if (im.has("first_rebuild")) {
      w.im_first_rebuild = im.choice("first_rebuild", kFirstRebuildNames);
    }
    if (im.has("initial_target")) w.im_initial_target = im.vector3("initial_target");
    if (w.im_first_rebuild == FirstRebuild::kAfterInterval && !im.has("initial_target"))
      im.fail("first_rebuild", "after-interval needs initial_target");
    if (im.has("tie_break")) {
      w.im_tie_break = im.choice("tie_break", kTieBreakNames);
    }
    im.finish();
    for (int a = 0; a < 3; ++a) {
      if ((w.max[a] - w.min[a]) / w.im_cell_size > 4096)
        im.fail("cell_size", "gives more than 4096 cells along an axis");
    }
  }
  {
    MapReader weapons = root.map("weapons");
    w.weapons.cooldown_clock = weapons.choice("cooldown_clock", kCooldownClockNames);
    w.weapons.start_loaded = weapons.choice("start", kWeaponStartNames);
    w.weapons.stop_to_fire = weapons.choice("on_fire", kOnFireNames);
    w.weapons.targeting = weapons.choice("targeting", kTargetingNames);
    // Optional (absent in files written before it existed: carry).
    if (weapons.has("cooldown_reset")) {
      w.weapons.cooldown_reset = weapons.choice("cooldown_reset", kCooldownResetNames);
    }
    weapons.finish();
  }
  w.motion = parse_motion(root.map("motion"), w);
  {
    MapReader fields = root.map("fields");
    w.target_law = fields.choice("target_law", kTargetLawNames);
    // Optional (absent in files written before it existed: gene).
    if (fields.has("target_sign")) w.target_sign = fields.choice("target_sign", kTargetSignNames);
    fields.finish();
  }
  w.chromosome_decoder = parse_decoder(root);
  root.finish();
  return w;
}

UnitCatalog parse_units(const std::string& path, const std::string& text) {
  MapReader root(path, parse_yaml(path, text), "");
  MapReader units = root.map("units");
  UnitCatalog catalog;
  for (const std::string& name : units.keys()) {
    MapReader u = units.map(name);
    UnitType t;
    t.name = name;
    t.max_hp = u.number("hp", 1e-9, kHuge);
    t.max_speed = u.number("max_speed", 0, kHuge);
    t.acceleration = u.number("acceleration", 0, kHuge);
    t.turn_rate = u.number("turn_rate", 0, 1e6) * std::numbers::pi / 180.0;
    t.climb_rate = u.number("climb_rate", 0, kHuge);
    t.damage_per_hit = u.number("damage", 0, kHuge);
    t.hits_per_attack = u.integer("hits", 1, 1000);
    t.weapon_range = u.number("range", 0, kHuge);
    t.weapon_cooldown = u.number("cooldown", 1e-6, kHuge);
    // Optional: absent in files written before it existed, no armour.
    if (u.has("armor")) t.armor = u.number("armor", 0, kHuge);
    u.finish();
    catalog.push_back(t);
  }
  units.finish();
  root.finish();
  if (catalog.empty()) root.fail("units", "no unit types defined");
  return catalog;
}

std::vector<ScenarioSpec> parse_scenarios(const std::string& path, const std::string& text,
                                          const UnitCatalog& catalog) {
  MapReader root(path, parse_yaml(path, text), "");
  MapReader all = root.map("scenarios");
  std::vector<ScenarioSpec> scenarios;
  for (const std::string& name : all.keys()) {
    MapReader sc = all.map(name);
    ScenarioSpec spec;
    spec.name = name;
    YAML::Node groups = sc.node("groups");
    if (!groups.IsSequence() || groups.size() == 0)
      sc.fail("groups", "expected a list of unit groups");
    std::array<int, kSideCount> per_side{};
    for (std::size_t k = 0; k < groups.size(); ++k) {
      MapReader g(path, groups[k], sc.path_of("groups") + "[" + std::to_string(k) + "]");
      GroupSpec group;
      group.side = g.choice("side", kSideNames);
      const std::string type = g.string("type");
      group.unit_type = find_unit_type(catalog, type);
      if (group.unit_type < 0) g.fail("type", "unknown unit type '" + type + "'");
      group.count = g.integer("count", 1, 100000);
      group.shape = g.choice("shape", kShapeNames);
      group.center = g.vector3("center");
      if (group.shape == Shape::kCube) {
        group.half_side = g.number("half_side", 0, kHuge);
      } else {
        group.radius = g.number("radius", 0, kHuge);
      }
      if (group.shape == Shape::kCloud) {
        group.shell_half_width = g.number("thickness", 0, kHuge);
      } else if (group.shape == Shape::kSpread) {
        // FastEcslent's spread: an integer, the half-width of the radius
        // and of the direction lattice.
        group.shell_half_width = g.integer("thickness", 1, 1000000);
      }
      if (group.shape == Shape::kCloud || group.shape == Shape::kSpread)
        group.centre_on_ground = g.choice("centring", kCentringNames);
      if (g.has("heading")) {
        YAML::Node h = g.node("heading");
        if (h.IsScalar() && h.Scalar() == "random") {
          group.random_heading = true;
        } else {
          group.heading = g.vector3("heading");
          if (group.heading.norm() == 0) g.fail("heading", "must not be the zero vector");
          group.random_heading = false;
        }
      }
      g.finish();
      per_side[group.side] += group.count;
      spec.groups.push_back(group);
    }
    if (per_side[kPlayer] == 0 || per_side[kOpponent] == 0)
      sc.fail("groups", "needs units on both sides (player and opponent)");
    sc.finish();
    scenarios.push_back(spec);
  }
  all.finish();
  root.finish();
  return scenarios;
}

namespace {

TargetRule read_target_rule(MapReader& m) {
  return m.choice("target", kTargetRuleNames);
}

// One block's explicit `target`, all 13 `fields` and `influence_map`.
ControllerParams read_explicit_block(MapReader& root) {
  ControllerParams p;
  p.target = read_target_rule(root);
  MapReader fields = root.map("fields");
  for (int f = 0; f < kFieldCount; ++f) {
    MapReader field = fields.map(std::string(kFieldNames[f]));
    p.fields[f].c = field.number("c", -kMaxCoefficient, kMaxCoefficient);
    // -8..8: the paper's -7..8, and FastEcslent's decoded exponents
    // (-7 .. 7.0625 in its c / x^e) negated into micro3d's c x^e.
    p.fields[f].e = field.number("e", -kMaxExponent, kMaxExponent);
    field.finish();
  }
  fields.finish();
  MapReader im = root.map("influence_map");
  p.im.radius = im.integer("radius", 0, 8);
  p.im.falloff = im.number("falloff", 0, 1);
  p.im.w_health = im.number("w_health", 0, 1);
  p.im.w_cooldown = im.number("w_cooldown", 0, 1);
  // Chromosomes give 0..8; hand-written controllers may weigh more
  // (FastEcslent's baseline uses 10).
  p.im.w_const = im.number("w_const", 0, 100);
  im.finish();
  return p;
}

// `chromosome:` (226 k bits, decoded onto `composition` when k > 1) with an
// optional `target`, or an explicit block for every type.
SideController read_side_block(MapReader& root, std::span<const int> composition,
                               const ChromosomeReading& reading) {
  if (!root.has("chromosome")) return read_explicit_block(root);
  const std::string text = root.string("chromosome");
  SideController side;
  try {
    const std::vector<std::uint8_t> bits = parse_chromosome_blocks(text);
    const bool one_block = bits.size() == static_cast<std::size_t>(kChromosomeBits);
    side = decode_side(bits, one_block ? std::span<const int>{} : composition, reading);
  } catch (const InputError& e) {
    std::string_view message = e.what();
    if (message.starts_with("chromosome: ")) message.remove_prefix(12);  // the key says it
    root.fail("chromosome", std::string(message));
  }
  if (root.has("target")) {
    const TargetRule rule = read_target_rule(root);
    for (TypeBlock& b : side.blocks) b.params.target = rule;
  }
  return side;
}

}  // namespace

ControllerParams parse_controller(const std::string& path, const std::string& text,
                                  const ChromosomeReading& reading) {
  MapReader root(path, parse_yaml(path, text), "");
  ControllerParams p;
  if (root.has("chromosome")) {
    try {
      p = decode(parse_chromosome(root.string("chromosome")), reading);
    } catch (const InputError& e) {
      root.fail("chromosome", e.what());
    }
    if (root.has("target")) p.target = read_target_rule(root);
  } else {
    p = read_explicit_block(root);
  }
  root.finish();
  return p;
}

SideController parse_side_controller(const std::string& path, const std::string& text,
                                     const UnitCatalog& units, std::span<const int> composition,
                                     const ChromosomeReading& reading) {
  MapReader root(path, parse_yaml(path, text), "");
  if (!root.has("types")) {
    SideController side = read_side_block(root, composition, reading);
    root.finish();
    return side;
  }
  SideController side;
  MapReader types = root.map("types");
  for (const std::string& name : types.keys()) {
    const int type = find_unit_type(units, name);
    if (type < 0) types.fail(name, "unknown unit type '" + name + "'");
    MapReader block = types.map(name);
    const SideController one = read_side_block(block, {}, reading);
    if (one.blocks.size() != 1) block.fail("chromosome", "a type's block has 226 bits");
    side.blocks.push_back({type, one.blocks[0].params});
    block.finish();
  }
  for (const int type : composition) {
    if (side.block_index(type) < 0)
      types.fail_here("no block for unit type '" + units[type].name + "' of the side");
  }
  types.finish();
  root.finish();
  return side;
}

WorldSpec load_world(const std::string& path) {
  return parse_world(path, read_text_file(path));
}

UnitCatalog load_units(const std::string& path) {
  return parse_units(path, read_text_file(path));
}

std::vector<ScenarioSpec> load_scenarios(const std::string& path, const UnitCatalog& units) {
  return parse_scenarios(path, read_text_file(path), units);
}

ControllerParams load_controller(const std::string& path, const ChromosomeReading& reading) {
  return parse_controller(path, read_text_file(path), reading);
}

SimConfig load_sim_config(const std::string& dir) {
  SimConfig c;
  c.dir = dir;
  c.world_text = read_text_file(dir + "/world.yaml");
  c.units_text = read_text_file(dir + "/units.yaml");
  c.scenarios_text = read_text_file(dir + "/scenarios.yaml");
  c.baseline_text = read_text_file(dir + "/baseline.yaml");
  c.world = parse_world(dir + "/world.yaml", c.world_text);
  c.units = parse_units(dir + "/units.yaml", c.units_text);
  c.scenarios = parse_scenarios(dir + "/scenarios.yaml", c.scenarios_text, c.units);
  c.baseline =
      parse_controller(dir + "/baseline.yaml", c.baseline_text, chromosome_reading(c.world));
  return c;
}

const ScenarioSpec& find_scenario(const SimConfig& config, const std::string& name) {
  std::string known;
  for (const auto& s : config.scenarios) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw InputError("unknown scenario '" + name + "' (known in " + config.dir +
                   "/scenarios.yaml: " + known + ")");
}

std::string resolve_config_dir(const std::string& explicit_dir) {
  if (!explicit_dir.empty()) return explicit_dir;
  if (const char* env = std::getenv("MICRO3D_CONFIG_DIR"); env && *env) return env;
  return MICRO3D_DEFAULT_CONFIG_DIR;
}

}  // namespace micro3d
