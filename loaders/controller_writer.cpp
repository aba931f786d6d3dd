#include "loaders/controller_writer.hpp"

#include <charconv>

namespace micro3d {
namespace {

// Controller parameters are finite (the loader bounds them).
std::string shortest(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

}  // namespace

void emit_controller(YAML::Emitter& out, const ControllerParams& p) {
  out << YAML::BeginMap;
  out << YAML::Key << "target" << YAML::Value << std::string(target_rule_name(p.target));
  out << YAML::Key << "fields" << YAML::Value << YAML::BeginMap;
  for (int f = 0; f < kFieldCount; ++f) {
    out << YAML::Key << std::string(kFieldNames[f]) << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "c" << YAML::Value << shortest(p.fields[f].c) << YAML::Key << "e"
        << YAML::Value << shortest(p.fields[f].e) << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::Key << "influence_map" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "radius" << YAML::Value << p.im.radius;
  out << YAML::Key << "falloff" << YAML::Value << shortest(p.im.falloff);
  out << YAML::Key << "w_health" << YAML::Value << shortest(p.im.w_health);
  out << YAML::Key << "w_cooldown" << YAML::Value << shortest(p.im.w_cooldown);
  out << YAML::Key << "w_const" << YAML::Value << shortest(p.im.w_const);
  out << YAML::EndMap << YAML::EndMap;
}

std::string controller_yaml(const ControllerParams& p) {
  YAML::Emitter out;
  emit_controller(out, p);
  return std::string(out.c_str()) + "\n";
}

void emit_side_controller(YAML::Emitter& out, const SideController& side,
                          const UnitCatalog& units) {
  if (side.blocks.size() == 1 && side.blocks[0].unit_type == kEveryType) {
    emit_controller(out, side.blocks[0].params);
    return;
  }
  out << YAML::BeginMap << YAML::Key << "types" << YAML::Value << YAML::BeginMap;
  for (const TypeBlock& b : side.blocks) {
    out << YAML::Key << (b.unit_type == kEveryType ? std::string("every") : units[b.unit_type].name)
        << YAML::Value;
    emit_controller(out, b.params);
  }
  out << YAML::EndMap << YAML::EndMap;
}

std::string side_controller_yaml(const SideController& side, const UnitCatalog& units) {
  YAML::Emitter out;
  emit_side_controller(out, side, units);
  return std::string(out.c_str()) + "\n";
}

}  // namespace micro3d
