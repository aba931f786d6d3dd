#include "replays/quantisation.hpp"

namespace micro3d::replay {

void snap_to_grid(Frame& f, const Quantisation& q) {
  auto snap = [](std::vector<double>& v, int bits) {
    for (double& x : v) x = dequantise(quantise(x, bits), bits);
  };
  for (auto* v : {&f.px, &f.py, &f.pz}) snap(*v, q.position_bits);
  for (auto* v : {&f.vx, &f.vy, &f.vz}) snap(*v, q.velocity_bits);
  for (auto* v : {&f.hx, &f.hy, &f.hz}) snap(*v, q.heading_bits);
  snap(f.hp, q.hp_bits);
  snap(f.cooldown, q.cooldown_bits);
  for (auto& t : f.im_target)
    for (double& x : t) x = dequantise(quantise(x, q.position_bits), q.position_bits);
}

}  // namespace micro3d::replay
