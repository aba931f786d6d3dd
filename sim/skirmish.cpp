#include "sim/skirmish.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "base/input_error.hpp"

namespace micro3d {

Skirmish::Skirmish(const SkirmishModel& model, std::span<const UnitPlacement> units)
    : model_(model), influence_map_(model.world) {
  SkirmishState& s = state_;
  const int n = static_cast<int>(units.size());
  s.unit_count = n;
  for (auto* v : {&s.px, &s.py, &s.pz, &s.vx, &s.vy, &s.vz, &s.hx, &s.hy, &s.hz, &s.speed, &s.hp,
                  &s.cooldown})
    v->assign(n, 0.0);
  s.alive.assign(n, 1);
  s.side.assign(n, 0);
  s.type.assign(n, 0);
  s.record_target.assign(n, -1);
  s.record_d2.assign(n, std::numeric_limits<double>::infinity());
  s.side_begin = {0, n};
  s.side_end = {n, n};
  motion_.resize(n);
  weapons_.resize(n);
  max_hp_.resize(n);

  int previous_side = 0;
  for (int i = 0; i < n; ++i) {
    const UnitPlacement& u = units[i];
    if (u.side < 0 || u.side >= kSideCount)
      throw InputError("unit " + std::to_string(i) + ": side must be 0 or 1");
    if (u.unit_type < 0 || u.unit_type >= static_cast<int>(model.types.size()))
      throw InputError("unit " + std::to_string(i) + ": unknown unit type");
    if (u.side < previous_side) throw InputError("units must be ordered side 0 first, then side 1");
    if (u.side != previous_side) s.side_end[0] = s.side_begin[1] = i;
    previous_side = u.side;
    const UnitType& t = model.types[u.unit_type];
    const Eigen::Vector3d h = u.heading.normalized();
    s.px[i] = u.position.x(), s.py[i] = u.position.y(), s.pz[i] = u.position.z();
    s.hx[i] = h.x(), s.hy[i] = h.y(), s.hz[i] = h.z();
    s.hp[i] = t.max_hp;
    s.side[i] = u.side;
    s.type[i] = u.unit_type;
    s.total_hp[u.side] += t.max_hp;
    s.alive_count[u.side] += 1;
    const double turn = t.turn_rate * model.world.dt;
    motion_[i] = {t.max_speed,    t.acceleration * model.world.dt,
                  std::cos(turn), std::sin(turn),
                  t.climb_rate,   turn};
    weapons_[i] = {t.weapon_range * t.weapon_range, t.weapon_cooldown, t.damage_per_hit,
                   t.hits_per_attack, t.armor};
    max_hp_[i] = t.max_hp;
    if (model.world.weapons.start_loaded) s.cooldown[i] = t.weapon_cooldown;
  }

  groups_ = make_control_groups(model, s);
  const int g = static_cast<int>(groups_.size());
  felt_.resize(g * g);
  for (int v = 0; v < g; ++v) {
    for (int o = 0; o < g; ++o)
      if (v != o) felt_[v * g + o].reserve(groups_[o].members.size() + kBlockPadding);
  }
  if (model.world.im_ownership == InfluenceOwnership::kOwnMap) {
    // FastEcslent's own map weighs each unit with its own side's one block.
    for (int side = 0; side < kSideCount; ++side) {
      if (side_group_count(side) > 1)
        throw InputError(
            "influence_map.ownership own-map needs one parameter block per side; side " +
            std::to_string(side) + " has several (use enemy-map for mixed sides)");
    }
  }
  if (model.world.im_first_rebuild == FirstRebuild::kAfterInterval) {
    // FastEcslent's lowest cell starts at its map's first cell, whose
    // centre world.yaml gives; every influence-map target is there until
    // the first rebuild.
    std::array<bool, kSideCount> first{true, true};
    for (ControlGroup& grp : groups_) {
      if (grp.params->target != TargetRule::kInfluenceMap) continue;
      grp.im_target = model.world.im_initial_target;
      grp.im_on = true;
      if (first[grp.side]) s.im_target[grp.side] = grp.im_target, first[grp.side] = false;
    }
  }
  motion_table_.assign(motion_);
  sources_.reserve(n);
  for (auto* v : {&fx_, &fy_, &fz_, &nearest_d2_}) v->assign(n, 0.0);
  desired_speed_.assign(n, kLawSpeed);
  nearest_.assign(n, -1);
  s.shots.reserve(n);
  s.deaths.reserve(n);
}

bool Skirmish::finished() const {
  const SkirmishState& s = state_;
  return settled_ || s.tick >= model_.world.tick_limit || s.alive_count[0] == 0 ||
         s.alive_count[1] == 0;
}

// The bound rests on sim/movement.hpp's laws: a unit's speed never exceeds
// the larger of its speed now and its max_speed (every law steps toward a
// desired speed of at most max_speed, or clamps to it), its horizontal step
// is at most speed x dt (the heading has unit length; under the 3D heading law
// the climb only takes from it), and the world box only shortens a step that
// starts inside it. So in k ticks two units' horizontal distance shrinks by at
// most k (b_i + b_j), b the bound of a tick's step, and the distance is at
// least the horizontal one. A shot needs its target within range at the start
// of a tick (fire_weapons reads distances before movement), or, under
// closest-ever targeting, a record within range.
bool Skirmish::out_of_reach_until_limit() const {
  const SkirmishState& s = state_;
  const WorldSpec& w = model_.world;
  const bool closest_ever = w.weapons.targeting == WeaponRules::Targeting::kClosestEver;
  std::array<double, kSideCount> step{0.0, 0.0};
  double reach = 0;
  for (int i = 0; i < s.unit_count; ++i) {
    if (!s.alive[i]) continue;
    // Outside the box a clamp could move a unit any distance in one tick.
    // Written so that a NaN coordinate also answers no.
    if (!(s.px[i] >= w.min.x() && s.px[i] <= w.max.x() && s.py[i] >= w.min.y() &&
          s.py[i] <= w.max.y()))
      return false;
    const int t = s.record_target[i];
    if (closest_ever && t >= 0 && s.alive[t] && s.record_d2[i] <= weapons_[i].range2) return false;
    // The relative margin covers a heading's length off 1 by rounding.
    const double v = std::max(s.speed[i], motion_table_.max_speed[i]) * (1 + 1e-9);
    step[s.side[i]] = std::max(step[s.side[i]], v * w.dt);
    reach = std::max(reach, std::sqrt(weapons_[i].range2));
  }
  const double ticks_left = w.tick_limit - s.tick;
  // One unit of distance beyond the bound absorbs the rounding of the
  // distances the weapons compare.
  reach += ticks_left * (step[0] + step[1]) + 1.0;
  const double reach2 = reach * reach;
  for (int i = s.side_begin[0]; i < s.side_end[0]; ++i) {
    if (!s.alive[i]) continue;
    for (int j = s.side_begin[1]; j < s.side_end[1]; ++j) {
      if (!s.alive[j]) continue;
      const double dx = s.px[i] - s.px[j], dy = s.py[i] - s.py[j];
      if (!(dx * dx + dy * dy > reach2)) return false;
    }
  }
  return true;
}

int Skirmish::side_group_count(int side) const {
  int count = 0;
  for (const ControlGroup& g : groups_) count += g.side == side;
  return count;
}

void Skirmish::update_influence_targets() {
  SkirmishState& s = state_;
  for (int side = 0; side < kSideCount; ++side) {
    const int enemy = 1 - side;
    bool sources_ready = false;
    bool first = true;
    for (ControlGroup& g : groups_) {
      if (g.side != side || g.params->target != TargetRule::kInfluenceMap) continue;
      if (!sources_ready) {
        sources_.clear();
        for (int j = s.side_begin[enemy]; j < s.side_end[enemy]; ++j) {
          if (!s.alive[j]) continue;
          sources_.push_back({Eigen::Vector3d(s.px[j], s.py[j], s.pz[j]), s.hp[j] / max_hp_[j],
                              std::max(0.0, s.cooldown[j]) / weapons_[j].cooldown});
        }
        sources_ready = true;
      }
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      int own = 0;
      for (const int i : g.members) {
        if (!s.alive[i]) continue;
        centroid += Eigen::Vector3d(s.px[i], s.py[i], s.pz[i]);
        ++own;
      }
      if (own > 0) centroid /= own;
      // Whose parameters weigh the enemies' influence (docs/MODEL.md): the
      // group's own, or (own-map, one block per side) the enemy side's.
      const ControllerParams& owner = model_.world.im_ownership == InfluenceOwnership::kOwnMap
                                          ? *enemy_params(side)
                                          : *g.params;
      influence_map_.build(sources_, owner.im);
      g.im_cell = model_.world.im_tie_break == TieBreak::kEntityOrder
                      ? influence_map_.lowest_cell_in_source_order()
                      : influence_map_.lowest_cell(centroid);
      g.im_on = g.im_cell >= 0;
      if (g.im_on) g.im_target = influence_map_.cell_center(g.im_cell);
      // The state (and replays) carry one target per side: its first group's.
      if (first) {
        s.im_target_cell[side] = g.im_cell;
        if (g.im_cell >= 0) s.im_target[side] = g.im_target;
        first = false;
      }
    }
  }
}

const ControllerParams* Skirmish::enemy_params(int side) const {
  for (const ControlGroup& g : groups_)
    if (g.side != side) return g.params;
  static const ControllerParams kNone{};
  return &kNone;
}

void Skirmish::gather_blocks() {
  const SkirmishState& s = state_;
  for (ControlGroup& g : groups_) {
    FieldBlock& b = g.block;
    b.clear();
    for (const int j : g.members) {
      if (!s.alive[j]) continue;
      const double h = s.hp[j] / max_hp_[j];
      const double w = std::max(0.0, s.cooldown[j]) / weapons_[j].cooldown;
      b.push(j, s.px[j], s.py[j], s.pz[j], h, w);
    }
    b.seal(*g.params);
  }
  // What each group's entries exert on every other group's units.
  const int n = static_cast<int>(groups_.size());
  for (int v = 0; v < n; ++v) {
    for (int o = 0; o < n; ++o) {
      if (v == o) continue;
      const Relation r = groups_[v].side == groups_[o].side ? Relation::kFriend : Relation::kEnemy;
      felt_terms(groups_[o].block, *groups_[v].params, r, felt_[v * n + o]);
    }
  }
}

namespace {

PairLaw friend_law(const ControllerParams& c) {
  return {c.fields[kFriendDistanceAttract], c.fields[kFriendDistanceRepel]};
}
PairLaw enemy_law(const ControllerParams& c) {
  return {c.fields[kEnemyDistanceAttract], c.fields[kEnemyDistanceRepel]};
}

}  // namespace

// Each entry's nearest entry of `other` (found by the last enemy pair loop)
// replaces its unit's nearest enemy when strictly closer: over several enemy
// groups, ties go to the earlier group.
void Skirmish::merge_nearest(const FieldBlock& own, const FieldBlock& other) {
  for (int k = 0; k < own.count; ++k) {
    const int entry = static_cast<int>(own.nearest[k]);
    const int i = own.unit[k];
    if (entry >= 0 && own.nearest_d2[k] < nearest_d2_[i])
      nearest_[i] = other.unit[entry], nearest_d2_[i] = own.nearest_d2[k];
  }
}

void Skirmish::compute_fields() {
  const SkirmishState& s = state_;
  const int n = static_cast<int>(groups_.size());
  // Friends within each group, then across the groups of one side.
  for (ControlGroup& g : groups_) accumulate_friend_pairs(g.block, friend_law(*g.params));
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      ControlGroup &ga = groups_[a], &gb = groups_[b];
      if (ga.side != gb.side) continue;
      accumulate_friend_pairs_between(ga.block, gb.block, friend_law(*ga.params),
                                      friend_law(*gb.params), felt_[a * n + b], felt_[b * n + a]);
    }
  }
  // Enemies, and each unit's nearest enemy.
  std::fill(nearest_.begin(), nearest_.end(), -1);
  std::fill(nearest_d2_.begin(), nearest_d2_.end(), std::numeric_limits<double>::infinity());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      ControlGroup &ga = groups_[a], &gb = groups_[b];
      if (ga.side == gb.side) continue;
      accumulate_enemy_pairs(ga.block, gb.block, enemy_law(*ga.params), enemy_law(*gb.params),
                             felt_[a * n + b], felt_[b * n + a]);
      merge_nearest(ga.block, gb.block);
      merge_nearest(gb.block, ga.block);
    }
  }
  // The target field, toward each group's target point.
  for (ControlGroup& g : groups_) {
    const ControllerParams& c = *g.params;
    FieldBlock& own = g.block;
    for (int k = 0; k < own.count; ++k) {
      const int nearest = nearest_[own.unit[k]];
      if (c.target == TargetRule::kNearestEnemy && nearest >= 0) {
        own.target_x[k] = s.px[nearest], own.target_y[k] = s.py[nearest];
        own.target_z[k] = s.pz[nearest], own.target_on[k] = 1;
      } else if (c.target == TargetRule::kInfluenceMap && g.im_on) {
        own.target_x[k] = g.im_target.x(), own.target_y[k] = g.im_target.y();
        own.target_z[k] = g.im_target.z(), own.target_on[k] = 1;
      }
    }
    // target_law is the law of the influence-map target, FastEcslent's only
    // target; the nearest-enemy target is the paper's baseline's ("move
    // towards ... the closest enemy unit"), which the engine does not have,
    // and keeps the bounded attraction under either law (docs/MODEL.md).
    // The same for the sign: the baseline's pull is attractive by its file.
    const bool nearest_enemy = c.target == TargetRule::kNearestEnemy;
    const TargetLaw law = nearest_enemy ? TargetLaw::kBounded : model_.world.target_law;
    const TargetSign sign = nearest_enemy ? TargetSign::kGene : model_.world.target_sign;
    add_target_field(own, c.fields[kTarget], law, sign);
    for (int k = 0; k < own.count; ++k) {
      const int i = own.unit[k];
      fx_[i] = own.fx[k], fy_[i] = own.fy[k], fz_[i] = own.fz[k];
    }
    if (c.target == TargetRule::kInfluenceMap && g.im_on) coast_near_target(g);
  }
}

void Skirmish::coast_near_target(const ControlGroup& g) {
  // FastEcslent's Micro::done(): near its target a unit keeps its heading
  // and altitude (a field along its own horizontal heading, or its 3D
  // heading under the heading law); the speed law is unchanged.
  const MotionRules& rules = model_.world.motion;
  if (rules.arrival != MotionRules::Arrival::kCoast) return;
  const SkirmishState& s = state_;
  const bool planar = rules.vertical_law == MotionRules::VerticalLaw::kAltitudeTarget;
  const double r2 = rules.arrival_radius * rules.arrival_radius;
  for (const int i : g.members) {
    if (!s.alive[i]) continue;
    const Eigen::Vector3d p(s.px[i], s.py[i], s.pz[i]);
    if ((p - g.im_target).squaredNorm() > r2) continue;
    fx_[i] = s.hx[i], fy_[i] = s.hy[i], fz_[i] = planar ? 0.0 : s.hz[i];
  }
}

void Skirmish::move_units(const double* desired_speed) {
  steer_and_move_all(state_, motion_table_, fx_, fy_, fz_, model_.world, desired_speed);
}

double Skirmish::law_desired_speed(int i, double fx, double fy, double fz) const {
  return micro3d::law_desired_speed(state_, i, motion_table_.max_speed[i], fx, fy, fz,
                                    model_.world);
}

void Skirmish::step(SteeringOverride* steering) {
  if (finished()) return;
  SkirmishState& s = state_;
  s.shots.clear();
  s.deaths.clear();
  const bool rebuild_now = s.tick > 0 || model_.world.im_first_rebuild == FirstRebuild::kStart;
  if (s.tick % model_.world.im_rebuild_interval == 0 && rebuild_now) update_influence_targets();
  gather_blocks();
  compute_fields();
  if (steering) {
    std::fill(desired_speed_.begin(), desired_speed_.end(), kLawSpeed);
    steering->steer(s, fx_, fy_, fz_, desired_speed_);
  }
  if (model_.world.weapons.targeting == WeaponRules::Targeting::kClosestEver) {
    // FastEcslent's DistanceMgr lowers each unit's record and never raises it.
    for (int i = 0; i < s.unit_count; ++i) {
      if (s.alive[i] && nearest_[i] >= 0 && nearest_d2_[i] < s.record_d2[i])
        s.record_d2[i] = nearest_d2_[i], s.record_target[i] = nearest_[i];
    }
    fire_weapons(s, weapons_, s.record_target, s.record_d2, model_.world.dt, model_.world.weapons);
  } else {
    fire_weapons(s, weapons_, nearest_, nearest_d2_, model_.world.dt, model_.world.weapons);
  }
  move_units(steering ? desired_speed_.data() : nullptr);
  s.tick += 1;
}

Outcome Skirmish::outcome() const {
  const SkirmishState& s = state_;
  Outcome o;
  o.ticks = settled_ ? model_.world.tick_limit : s.tick;
  for (int side = 0; side < kSideCount; ++side) {
    o.units[side] = s.side_end[side] - s.side_begin[side];
    o.alive[side] = s.alive_count[side];
    o.damage_dealt[side] = s.damage_dealt[side];
    o.total_hp[side] = s.total_hp[side];
  }
  if (o.alive[0] > 0 && o.alive[1] == 0) o.winner = 0;
  if (o.alive[1] > 0 && o.alive[0] == 0) o.winner = 1;
  const SideObjectives player = objectives_of(o, kPlayer);
  o.damage_done = player.damage_done;
  o.survival = player.survival;
  return o;
}

SideObjectives objectives_of(const Outcome& o, int side) {
  const int other = 1 - side;
  SideObjectives r;
  r.damage_done = o.total_hp[other] > 0 ? o.damage_dealt[side] / o.total_hp[other] : 0.0;
  r.survival = o.total_hp[side] > 0 ? 1.0 - o.damage_dealt[other] / o.total_hp[side] : 1.0;
  return r;
}

Outcome Skirmish::run(SkirmishObserver* observer) {
  if (observer) observer->on_start(model_, state_);
  // How often run() asks out_of_reach_until_limit (a pass over the enemy
  // pairs): at most this many ticks are run that could have been skipped.
  constexpr int kReachCheckInterval = 8;
  while (!finished()) {
    step();
    if (observer) {
      observer->on_tick(model_, state_);
    } else if (state_.tick % kReachCheckInterval == 0 && !finished()) {
      settled_ = out_of_reach_until_limit();
    }
  }
  const Outcome o = outcome();
  if (observer) observer->on_end(model_, state_, o);
  return o;
}

Outcome run_skirmish(const SkirmishModel& model, const ScenarioSpec& scenario, std::uint64_t seed,
                     SkirmishObserver* observer) {
  const std::vector<UnitPlacement> units = place_units(scenario, seed);
  Skirmish skirmish(model, units);
  return skirmish.run(observer);
}

}  // namespace micro3d
