#include "render/playback.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "replays/member_role.hpp"

namespace micro3d::render {

std::string member_title(const replay::MemberInfo& member) {
  const std::string words = replay::role_words(member.role);
  return "member " + std::to_string(member.id) + (words.empty() ? "" : " (" + words + ")");
}

Playback::Playback(const replay::Replay& replay, const RenderStyle& style, GhostUnits ghosts)
    : replay_(replay),
      style_(style),
      behaviour_(replay::analyse_behaviour(ghosts.host ? *ghosts.host : replay)),
      ghosts_(std::move(ghosts)) {
  std::vector<std::string> type_names;
  for (const auto& t : replay.meta.types) type_names.push_back(t.name);
  looks_ = unit_type_looks(style, type_names);
  const int n = static_cast<int>(replay.meta.units.size());
  death_tick_.assign(n, -1);
  for (const auto& d : replay.deaths) death_tick_[d.unit] = d.tick;
  damage_by_tick_.assign(replay.frames.size(), {0, 0});
  std::array<double, 2> sum{0, 0};
  std::size_t s = 0;
  for (std::size_t t = 0; t < replay.frames.size(); ++t) {
    for (; s < replay.shots.size() && replay.shots[s].tick <= static_cast<int>(t); ++s)
      sum[replay.meta.units[replay.shots[s].shooter].side & 1] += replay.shots[s].damage;
    damage_by_tick_[t] = sum;
  }
}

double Playback::duration() const {
  return (static_cast<double>(replay_.frames.size()) - 1) * replay_.meta.dt;
}

WorldBox Playback::world() const {
  WorldBox w;
  for (int a = 0; a < 3; ++a)
    w.min[a] = replay_.meta.world_min[a], w.max[a] = replay_.meta.world_max[a];
  return w;
}

void Playback::locate(double t, int& k, double& a) const {
  const int last = static_cast<int>(replay_.frames.size()) - 1;
  const double u = std::clamp(t / replay_.meta.dt, 0.0, static_cast<double>(last));
  k = std::min(static_cast<int>(std::floor(u)), std::max(last - 1, 0));
  a = last == 0 ? 0 : u - k;
}

Eigen::Vector3d Playback::position(int i, int k, double a) const {
  const auto& f0 = replay_.frames[k];
  const auto& f1 = replay_.frames[std::min<std::size_t>(k + 1, replay_.frames.size() - 1)];
  return {f0.px[i] + a * (f1.px[i] - f0.px[i]), f0.py[i] + a * (f1.py[i] - f0.py[i]),
          f0.pz[i] + a * (f1.pz[i] - f0.pz[i])};
}

Eigen::Vector3d Playback::heading(int i, int k, double a) const {
  const auto& f0 = replay_.frames[k];
  const auto& f1 = replay_.frames[std::min<std::size_t>(k + 1, replay_.frames.size() - 1)];
  const Eigen::Vector3d h(f0.hx[i] + a * (f1.hx[i] - f0.hx[i]),
                          f0.hy[i] + a * (f1.hy[i] - f0.hy[i]),
                          f0.hz[i] + a * (f1.hz[i] - f0.hz[i]));
  return h.norm() > 1e-6 ? Eigen::Vector3d(h.normalized()) : Eigen::Vector3d::UnitX();
}

Eigen::Vector3d Playback::heading_at(int unit, double t) const {
  int k;
  double a;
  locate(t, k, a);
  return heading(unit, k, a);
}

Eigen::Vector3d Playback::position_at(int unit, double t) const {
  int k;
  double a;
  locate(t, k, a);
  return position(unit, k, a);
}

// A unit that dies in tick d is shown alive until game time d dt, when its
// last recorded state is reached.
bool Playback::alive_at(int i, int k, double a, double* since_death) const {
  const int d = death_tick_[i];
  const double u = k + a;
  if (d < 0 || u < d) return true;
  if (since_death) *since_death = (u - d) * replay_.meta.dt;
  return false;
}

bool Playback::alive(int unit, double t) const {
  int k;
  double a;
  locate(t, k, a);
  return alive_at(unit, k, a, nullptr);
}

void Playback::living_positions(double t, std::vector<Eigen::Vector3d>& out) const {
  out.clear();
  int k;
  double a;
  locate(t, k, a);
  for (int i = 0; i < static_cast<int>(replay_.meta.units.size()); ++i)
    if (alive_at(i, k, a, nullptr)) out.push_back(position(i, k, a));
}

void Playback::scene_at(double t, SceneFrame& out) const {
  int k;
  double a;
  locate(t, k, a);
  const auto& f0 = replay_.frames[k];
  const auto& f1 = replay_.frames[std::min<std::size_t>(k + 1, replay_.frames.size() - 1)];
  const int n = static_cast<int>(replay_.meta.units.size());
  const double dt = replay_.meta.dt;
  out.units.resize(n);
  out.trails.resize(n);
  for (int i = 0; i < n; ++i) {
    UnitDraw& u = out.units[i];
    u.side = replay_.meta.units[i].side;
    u.type = replay_.meta.units[i].type;
    u.mesh = looks_[u.type].mesh;
    u.size = looks_[u.type].size;
    u.position = position(i, k, a);
    u.heading = heading(i, k, a);
    const double max_hp = replay_.meta.types[u.type].max_hp;
    const double hp = f0.hp[i] + a * (f1.hp[i] - f0.hp[i]);
    u.hp_fraction = max_hp > 0 ? std::clamp(hp / max_hp, 0.0, 1.0) : 0;
    u.since_death = -1;
    u.alive = alive_at(i, k, a, &u.since_death);
    u.reach = replay_.meta.types[u.type].weapon_range;
    // The tick's own value, not interpolated: a shot resets it from near 0
    // to 1 within one tick, which interpolation would draw as a backward sweep.
    u.cooldown = std::clamp(a < 1 ? f0.cooldown[i] : f1.cooldown[i], 0.0, 1.0);
    u.alpha = ghosts_.has(i) ? ghosts_.alpha : 1;

    // The trail: recorded positions of the last trail_seconds, then now.
    TrailDraw& trail = out.trails[i];
    trail.side = u.side;
    trail.alpha = u.alpha;
    trail.points.clear();
    if (u.alive) {
      const int span = static_cast<int>(std::ceil(style_.trail_seconds / dt));
      for (int j = std::max(0, k - span + 1); j <= k; ++j)
        trail.points.emplace_back(replay_.frames[j].px[i], replay_.frames[j].py[i],
                                  replay_.frames[j].pz[i]);
      trail.points.push_back(u.position);
    }
  }

  out.tracers.clear();
  const double u_now = k + a;
  const double life_ticks = style_.tracer_seconds / dt;
  auto first = std::lower_bound(replay_.shots.begin(), replay_.shots.end(), u_now - life_ticks,
                                [](const replay::Shot& s, double tick) { return s.tick < tick; });
  for (auto it = first; it != replay_.shots.end() && it->tick <= u_now; ++it) {
    const auto& f = replay_.frames[std::max(0, it->tick - 1)];
    TracerDraw tr;
    tr.from = {f.px[it->shooter], f.py[it->shooter], f.pz[it->shooter]};
    tr.to = {f.px[it->target], f.py[it->target], f.pz[it->target]};
    tr.side = replay_.meta.units[it->shooter].side;
    tr.age = std::clamp((u_now - it->tick) / life_ticks, 0.0, 1.0);
    out.tracers.push_back(tr);
  }

  for (int s = 0; s < 2; ++s) {
    out.im_targets[s].reset();
    if (style_.show_im_targets && f0.im_cell[s] >= 0)
      out.im_targets[s] =
          Eigen::Vector3d(f0.im_target[s][0], f0.im_target[s][1], f0.im_target[s][2]);
  }
}

HudState Playback::hud_at(double t) const {
  int k;
  double a;
  locate(t, k, a);
  // With ghosts the HUD tells the host's skirmish: its sides and units.
  const auto& meta = ghosts_.host ? ghosts_.host->meta : replay_.meta;
  const int now = a > 0.5 ? std::min<int>(k + 1, replay_.frames.size() - 1) : k;
  HudState h;
  h.game_time = std::clamp(t, 0.0, duration());
  h.game_length = duration();
  for (int side = 0; side < 2; ++side) {
    h.side_units[side] = replay::side_units(meta, side);
    h.side_controllers[side] = replay::controller_label(meta, side);
  }
  h.side_names = replay::short_side_names(meta);
  // Each side's types in the catalog's order (behaviour_.types has them).
  std::array<std::vector<int>, 2> slot;  // per side, per type: index in h.types, or -1
  for (int side = 0; side < 2; ++side) {
    slot[side].assign(meta.types.size(), -1);
    for (const replay::TypeBehaviour& tb : behaviour_.types[side]) {
      slot[side][tb.type] = static_cast<int>(h.types[side].size());
      h.types[side].push_back({meta.types[tb.type].name, looks_[tb.type].mesh, 0, 0});
    }
  }
  for (int i = 0; i < static_cast<int>(meta.units.size()); ++i) {
    const int side = meta.units[i].side & 1;
    const bool alive = alive_at(i, k, a, nullptr);  // the host's units come first
    h.units[side] += 1;
    h.alive[side] += alive ? 1 : 0;
    const int s = slot[side][meta.units[i].type];
    if (s >= 0) h.types[side][s].units += 1, h.types[side][s].alive += alive ? 1 : 0;
  }
  h.timeline = style_.timeline;
  if (duration() > 0)
    for (const replay::Death& d : replay_.deaths)
      if (!ghosts_.has(d.unit))
        h.deaths.push_back({d.tick * meta.dt / duration(), meta.units[d.unit].side & 1});
  const auto& total = replay_.summary.total_hp;
  h.damage_done = total[1] > 0 ? damage_by_tick_[now][0] / total[1] : 0;
  h.survival = total[0] > 0 ? 1 - damage_by_tick_[now][1] / total[0] : 1;
  char line[256];
  std::snprintf(line, sizeof line, "%s, seed %llu", meta.scenario.c_str(),
                static_cast<unsigned long long>(meta.seed));
  h.scenario = line;
  h.scenario_name = meta.scenario;
  if (meta.member.present) {
    h.member = member_title(meta.member);
    std::snprintf(line, sizeof line, "  damage done %.3f  survival %.3f", meta.member.damage_done,
                  meta.member.survival);
    h.member += line;
  } else {
    h.member = replay::side_description(meta, 0);
  }
  if (ghosts_.host) h.member += "   translucent: " + ghosts_.title;
  // The side a front member's chromosome drives (the opponent in a zealot
  // run); without a member, the player.
  const int evolving = meta.member.present ? meta.member.side : 0;
  h.behaviour = replay::behaviour_text(behaviour_, meta, evolving);
  h.behaviour_side = evolving;
  if (t >= duration() && duration() > 0) {
    const int w = replay_.summary.winner;
    // "FZealots win", "player wins".
    const bool plural = w >= 0 && h.side_names[w] != meta.sides[w].name;
    h.outcome = w < 0 ? "no winner" : h.side_names[w] + (plural ? " win" : " wins");
  }
  return h;
}

}  // namespace micro3d::render
