#include "tests/test_support.hpp"

#include <cmath>

namespace micro3d::test {

const SimConfig& paper_config() {
  static const SimConfig config = load_sim_config(MICRO3D_TEST_CONFIG_DIR "/paper-words");
  return config;
}

const SimConfig& default_config() {
  static const SimConfig config = load_sim_config(MICRO3D_TEST_CONFIG_DIR);
  return config;
}

ControllerParams zero_controller(TargetRule rule) {
  ControllerParams p;
  p.target = rule;
  return p;
}

SkirmishModel paper_model(const ControllerParams& player, const ControllerParams& opponent) {
  SkirmishModel m;
  m.world = paper_config().world;
  m.types = paper_config().units;
  m.controllers = {player, opponent};
  return m;
}

UnitType dummy_type(double hp) {
  UnitType t;
  t.name = "Dummy";
  t.max_hp = hp;
  t.max_speed = 0;
  t.acceleration = 0;
  t.turn_rate = 0;
  t.climb_rate = 0;
  t.damage_per_hit = 0;
  t.hits_per_attack = 1;
  t.weapon_range = 0;
  t.weapon_cooldown = 1;
  return t;
}

UnitPlacement place(int side, int type, double x, double y, double z, Eigen::Vector3d heading) {
  UnitPlacement u;
  u.side = side;
  u.unit_type = type;
  u.position = Eigen::Vector3d(x, y, z);
  u.heading = heading.normalized();
  return u;
}

double distance(const SkirmishState& s, int i, int j) {
  return std::hypot(s.px[i] - s.px[j], s.py[i] - s.py[j], s.pz[i] - s.pz[j]);
}

}  // namespace micro3d::test
