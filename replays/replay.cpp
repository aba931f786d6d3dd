#include "replays/replay.hpp"

namespace micro3d::replay {

void Frame::resize(int units) {
  for (auto* v : {&px, &py, &pz, &vx, &vy, &vz, &hx, &hy, &hz, &hp, &cooldown})
    v->assign(units, 0.0);
  alive.assign(units, 0);
}

namespace {

std::string composition_text(const Metadata& meta, int side, bool plural) {
  std::vector<int> counts(meta.types.size(), 0);
  for (const UnitInfo& u : meta.units)
    if (u.side == side && u.type >= 0 && u.type < static_cast<int>(counts.size())) ++counts[u.type];
  std::string text;
  for (std::size_t t = 0; t < counts.size(); ++t) {
    if (!counts[t]) continue;
    if (!text.empty()) text += " + ";
    text += std::to_string(counts[t]) + " " + meta.types[t].name;
    if (plural && counts[t] != 1) text += "s";
  }
  return text;
}

// The one unit type side `side` has, or -1 if it has none or several.
int only_type(const Metadata& meta, int side) {
  int type = -1;
  for (const UnitInfo& u : meta.units) {
    if (u.side != side) continue;
    if (type >= 0 && u.type != type) return -1;
    type = u.type;
  }
  return type;
}

}  // namespace

std::string side_composition(const Metadata& meta, int side) {
  return composition_text(meta, side, false);
}

std::string side_units(const Metadata& meta, int side) {
  return composition_text(meta, side, true);
}

std::string controller_label(const Metadata& meta, int side) {
  const SideInfo& s = meta.sides[side & 1];
  if (!s.label.empty()) return s.label;
  if (s.controller == "baseline") return "baseline AI";
  if (s.controller == "params") return "parameter file";
  if (s.controller == "chromosome") return "evolved chromosome";
  return s.controller;
}

std::array<std::string, kSides> short_side_names(const Metadata& meta) {
  std::array<std::string, kSides> names{meta.sides[0].name, meta.sides[1].name};
  const int types[kSides] = {only_type(meta, 0), only_type(meta, 1)};
  const int known = static_cast<int>(meta.types.size());
  if (types[0] < 0 || types[1] < 0 || types[0] == types[1] || types[0] >= known ||
      types[1] >= known)
    return names;
  for (int side = 0; side < kSides; ++side) names[side] = meta.types[types[side]].name + "s";
  return names;
}

std::string side_description(const Metadata& meta, int side) {
  const std::string units = side_units(meta, side);
  return units.empty() ? controller_label(meta, side) : units + ": " + controller_label(meta, side);
}

}  // namespace micro3d::replay
