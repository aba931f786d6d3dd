#include "recorder/state_frame.hpp"

#include <algorithm>

namespace micro3d {

void describe_units(const SkirmishModel& model, const SkirmishState& s, replay::Metadata& meta) {
  meta.types.clear();
  for (const UnitType& t : model.types)
    meta.types.push_back({t.name, t.max_hp, t.max_speed, t.weapon_range, t.weapon_cooldown,
                          t.damage_per_hit * t.hits_per_attack});
  meta.units.clear();
  for (int i = 0; i < s.unit_count; ++i) meta.units.push_back({s.type[i], s.side[i]});
  meta.dt = model.world.dt;
  meta.tick_limit = model.world.tick_limit;
  for (int a = 0; a < 3; ++a)
    meta.world_min[a] = model.world.min[a], meta.world_max[a] = model.world.max[a];
}

void fill_frame(const SkirmishModel& model, const SkirmishState& s, replay::Frame& f) {
  f.tick = s.tick;
  std::copy(s.px.begin(), s.px.end(), f.px.begin());
  std::copy(s.py.begin(), s.py.end(), f.py.begin());
  std::copy(s.pz.begin(), s.pz.end(), f.pz.begin());
  std::copy(s.vx.begin(), s.vx.end(), f.vx.begin());
  std::copy(s.vy.begin(), s.vy.end(), f.vy.begin());
  std::copy(s.vz.begin(), s.vz.end(), f.vz.begin());
  std::copy(s.hx.begin(), s.hx.end(), f.hx.begin());
  std::copy(s.hy.begin(), s.hy.end(), f.hy.begin());
  std::copy(s.hz.begin(), s.hz.end(), f.hz.begin());
  std::copy(s.hp.begin(), s.hp.end(), f.hp.begin());
  std::copy(s.alive.begin(), s.alive.end(), f.alive.begin());
  for (int i = 0; i < s.unit_count; ++i) {
    // The simulator lets cooldown run below zero (carry); a viewer wants the
    // share of the cooldown still to go.
    const double full = model.types[s.type[i]].weapon_cooldown;
    f.cooldown[i] = std::clamp(s.cooldown[i] / full, 0.0, 1.0);
  }
  for (int side = 0; side < kSideCount; ++side) {
    f.im_cell[side] = s.im_target_cell[side];
    for (int a = 0; a < 3; ++a) f.im_target[side][a] = s.im_target[side][a];
  }
}

void fill_events(const SkirmishState& s, std::vector<replay::Shot>& shots,
                 std::vector<replay::Death>& deaths) {
  shots.clear();
  deaths.clear();
  for (const ShotEvent& e : s.shots) shots.push_back({e.tick, e.shooter, e.target, e.damage});
  for (const DeathEvent& e : s.deaths) deaths.push_back({e.tick, e.unit});
}

replay::Summary summary_of(const Outcome& o) {
  replay::Summary r;
  r.ticks = o.ticks;
  for (int side = 0; side < kSideCount; ++side) {
    r.alive[side] = o.alive[side];
    r.damage_dealt[side] = o.damage_dealt[side];
    r.total_hp[side] = o.total_hp[side];
  }
  r.winner = o.winner;
  r.damage_done = o.damage_done;
  r.survival = o.survival;
  return r;
}

Outcome outcome_of(const replay::Metadata& meta, const replay::Summary& s) {
  Outcome o;
  o.ticks = s.ticks;
  for (const replay::UnitInfo& u : meta.units) ++o.units[u.side];
  for (int side = 0; side < kSideCount; ++side) {
    o.alive[side] = s.alive[side];
    o.damage_dealt[side] = s.damage_dealt[side];
    o.total_hp[side] = s.total_hp[side];
  }
  o.winner = s.winner;
  o.damage_done = s.damage_done;
  o.survival = s.survival;
  return o;
}

}  // namespace micro3d
