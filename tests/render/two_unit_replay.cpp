#include "tests/render/two_unit_replay.hpp"

#include <cmath>

namespace micro3d::test {

replay::Replay two_unit_replay(const std::string& scenario, double seconds,
                               const Eigen::Vector3d& world_max,
                               const std::function<void(int, replay::Frame&)>& place) {
  replay::Replay r;
  r.meta.program = "test";
  r.meta.scenario = scenario;
  r.meta.seed = 1;
  r.meta.dt = 0.1;
  r.meta.tick_limit = 100000;
  r.meta.world_min = {0, 0, 0};
  r.meta.world_max = {world_max.x(), world_max.y(), world_max.z()};
  r.meta.types = {{"FVulture", 80, 64, 256, 1.1, 20}, {"FZealot", 160, 40, 224, 1.24, 32}};
  r.meta.units = {{0, 0}, {1, 1}};
  r.meta.sides[0] = {"player", "params", "", ""};
  r.meta.sides[1] = {"opponent", "baseline", "", ""};
  const int frames = static_cast<int>(std::lround(seconds / r.meta.dt)) + 1;
  for (int t = 0; t < frames; ++t) {
    replay::Frame f;
    f.resize(2);
    f.tick = t;
    f.hp = {80, 160};
    f.alive = {1, 1};
    place(t, f);
    r.frames.push_back(f);
  }
  r.summary.ticks = frames - 1;
  r.summary.alive = {1, 1};
  r.summary.total_hp = {80, 160};
  return r;
}

}  // namespace micro3d::test
