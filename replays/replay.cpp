#include "replays/replay.hpp"

namespace micro3d::replay {

void Frame::resize(int units) {
  for (auto* v : {&px, &py, &pz, &vx, &vy, &vz, &hx, &hy, &hz, &hp, &cooldown})
    v->assign(units, 0.0);
  alive.assign(units, 0);
}

}  // namespace micro3d::replay
