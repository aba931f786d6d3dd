#include "replays/replay.hpp"

namespace micro3d::replay {

void Frame::resize(int units) {
  for (auto* v : {&px, &py, &pz, &vx, &vy, &vz, &hx, &hy, &hz, &hp, &cooldown})
    v->assign(units, 0.0);
  alive.assign(units, 0);
}

std::string side_composition(const Metadata& meta, int side) {
  std::vector<int> counts(meta.types.size(), 0);
  for (const UnitInfo& u : meta.units)
    if (u.side == side && u.type >= 0 && u.type < static_cast<int>(counts.size())) ++counts[u.type];
  std::string text;
  for (std::size_t t = 0; t < counts.size(); ++t) {
    if (!counts[t]) continue;
    if (!text.empty()) text += " + ";
    text += std::to_string(counts[t]) + " " + meta.types[t].name;
  }
  return text;
}

}  // namespace micro3d::replay
