#include "replays/behaviour.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

namespace micro3d::replay {
namespace {

// Thresholds of the labels; docs/BEHAVIOUR.md gives the reasoning at length.

// A unit counts as moving away from a point when its velocity's component
// away from it exceeds this fraction of its top speed: a unit crossing in
// front of its target, or drifting at rest, has a tiny component of either
// sign, and that is not retreating.
constexpr double kAwaySpeedFraction = 0.1;

// Whether a side fights: it fires at a tenth or more of what its weapons
// allow. Kiting is a way of fighting, fleeing a way of not fighting (the
// paper's fleeing "simply minimizes damage to friendly units"), so this one
// rate keeps the two apart: a runner's rare parting shot is not kiting.
constexpr double kFightFireRate = 0.1;

// Kiting: more often than not, shots are fired while backing off, and in
// contact the unit can hit without being hit. The minima keep a side that
// fired a few times or touched the enemy for a moment from being labelled by
// chance.
constexpr int kMinShots = 10;         // three or four volleys of a group of three
constexpr int kMinContactTicks = 20;  // unit-ticks; 2 s of one unit at dt = 0.1
constexpr double kKiteAwayShare = 0.5;
constexpr double kKiteOutrangingShare = 0.5;

// Standing off: a side that fights and, in contact, can hit without being
// hit nine times in ten, yet fires most shots without backing off (not
// kiting): it holds a firing position out of the enemy's reach, which needs
// no retreat when the enemy's reach is far shorter than its own. What the
// evolved members labelled none did (docs/BEHAVIOUR.md, "Standing off").
constexpr double kStandoffOutrangingShare = 0.9;

// Englobing: a hemisphere shell of attackers has a balance of 0.5 (its mean
// direction has length 1/2), so above it the victim is more than half
// enclosed. The 3D term rules out a pincer or a ring in one plane, which
// balance alone cannot tell from a sphere; 0.25 is a ring thickened into a
// band of elevations from -30 to +30 degrees.
constexpr int kMinSurroundSamples = 10;
constexpr double kEnglobeSurround = 0.5;
constexpr double kEnglobe3d = 0.25;

// Fleeing: more often than not running from the nearest enemy with nothing
// to shoot at (a unit wandering far from the enemy moves away from it about
// half the time by chance), and not fighting.
constexpr int kMinUnitTicks = 50;
constexpr double kFleeRetreatShare = 0.5;

// Turning: a unit counts as moving when its horizontal speed is at least this
// fraction of its top speed in both frames; below it a heading is rounding
// noise (replays quantise velocity) and a unit at rest has none.
constexpr double kMovingSpeedFraction = 0.1;

// Dispersing: on average half as spread again as at the start.
constexpr int kMinSpreadFrames = 50;
constexpr double kDisperseRatio = 1.5;

double ratio(double part, double whole) {
  return whole > 0 ? part / whole : 0;
}

bool complete(const Frame& f, std::size_t n) {
  for (const auto* v : {&f.px, &f.py, &f.pz, &f.vx, &f.vy, &f.vz})
    if (v->size() < n) return false;
  return f.alive.size() >= n;
}

// Closed form for symmetric 3x3 matrices (Smith 1961): the moment matrices
// here are tiny and well scaled, so an iterative solver buys nothing.
double smallest_eigenvalue(double xx, double yy, double zz, double xy, double xz, double yz) {
  const double off = xy * xy + xz * xz + yz * yz;
  if (off == 0) return std::max(0.0, std::min({xx, yy, zz}));
  const double q = (xx + yy + zz) / 3;
  const double p2 = (xx - q) * (xx - q) + (yy - q) * (yy - q) + (zz - q) * (zz - q) + 2 * off;
  const double p = std::sqrt(p2 / 6);
  const double b00 = (xx - q) / p, b11 = (yy - q) / p, b22 = (zz - q) / p;
  const double b01 = xy / p, b02 = xz / p, b12 = yz / p;
  const double det =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
  // M is positive semi-definite; rounding may still dip a hair below zero.
  return std::max(0.0, q + 2 * p * std::cos(phi + 2 * std::numbers::pi / 3));
}

struct UnitConstants {
  int side = -1;  // -1: a unit the metrics ignore (bad side or type)
  double range = 0, range2 = 0;
  double away_speed = 0;      // the radial speed above which it is moving away
  double moving_speed = 0;    // the horizontal speed above which its heading counts
  double shots_per_tick = 0;  // its weapon's top rate
};

// Directions from one victim to the units that have it in range.
struct VictimSums {
  int count = 0;
  double x = 0, y = 0, z = 0;
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

struct SideSums {
  int unit_ticks = 0, contact = 0, outranging = 0, retreat = 0;
  double possible_shots = 0;
  double own_sum = 0, enemy_sum = 0;
  int own_n = 0, enemy_n = 0;
  int away_shots = 0, across_shots = 0, geometry_shots = 0;
  int surround_n = 0;
  double surround_sum = 0, surround_3d_sum = 0;
  int spread_n = 0;
  double spread_sum = 0, altitude_spread_sum = 0;
  int climb_reversals = 0;
  double motion_seconds = 0;
  int turn_n = 0, tight_turns = 0;
  double turn_rate_sum = 0;
};

bool moving_away(double vx, double vy, double vz, double ax, double ay, double az, double dist,
                 double threshold) {
  return dist > 0 && (vx * ax + vy * ay + vz * az) / dist > threshold;
}

// Across the line from the point to the unit: the velocity's part
// perpendicular to it is faster than its part along it (either way) and than
// `threshold`, the moving-away speed: a unit circling its target, or
// sweeping past it, rather than closing or backing off.
bool moving_across(double vx, double vy, double vz, double ax, double ay, double az, double dist,
                   double threshold) {
  if (dist <= 0) return false;
  const double along = (vx * ax + vy * ay + vz * az) / dist;
  const double across2 = std::max(0.0, vx * vx + vy * vy + vz * vz - along * along);
  return across2 > along * along && across2 > threshold * threshold;
}

// Per-frame scratch, sized once for the replay's units.
struct FrameScratch {
  std::vector<double> nearest_d2;
  std::vector<int> nearest;
  std::vector<std::uint8_t> can_hit, threatened;
  std::vector<VictimSums> victims;

  explicit FrameScratch(std::size_t n)
      : nearest_d2(n), nearest(n), can_hit(n), threatened(n), victims(n) {}
  void reset() {
    std::fill(nearest_d2.begin(), nearest_d2.end(), std::numeric_limits<double>::infinity());
    std::fill(nearest.begin(), nearest.end(), -1);
    std::fill(can_hit.begin(), can_hit.end(), 0);
    std::fill(threatened.begin(), threatened.end(), 0);
    std::fill(victims.begin(), victims.end(), VictimSums{});
  }
};

void add_direction(VictimSums& v, double sx, double sy, double sz) {
  ++v.count;
  v.x += sx, v.y += sy, v.z += sz;
  v.xx += sx * sx, v.yy += sy * sy, v.zz += sz * sz;
  v.xy += sx * sy, v.xz += sx * sz, v.yz += sy * sz;
}

// The units of one type of one side, measured as if they were the whole
// side: the side's other units are left out of the pass (they are neither
// enemies nor attackers of anyone), the other side is kept whole.
struct TypeGroup {
  int side = -1;  // -1: no group, every unit counts
  int type = -1;
};

bool left_out(const UnitInfo& u, const TypeGroup& group) {
  return u.side == group.side && u.type != group.type;
}

// One pass over a replay: the sums of every metric, then the metrics and
// labels of each side. Stages in the order they run.
class BehaviourPass {
 public:
  BehaviourPass(const Replay& replay, TypeGroup group)
      : replay_(replay), group_(group), n_(replay.meta.units.size()), unit_(n_), scratch_(n_) {
    read_unit_constants();
  }

  Behaviour run() {
    const Frame* previous = nullptr;
    for (std::size_t fi = 0; fi < replay_.frames.size(); ++fi) {
      const Frame& f = replay_.frames[fi];
      if (!complete(f, n_)) {
        previous = nullptr;
        continue;
      }
      scratch_.reset();
      find_pairs(f);
      tally_units(f);
      if (previous) tally_motion(*previous, f);
      tally_spread(f, fi == 0);
      previous = &f;
    }
    tally_shots();
    for (int side = 0; side < kSides; ++side) finish_side(side);
    return out_;
  }

 private:
  void read_unit_constants() {
    const Metadata& meta = replay_.meta;
    for (std::size_t i = 0; i < n_; ++i) {
      const UnitInfo& u = meta.units[i];
      if (u.side < 0 || u.side >= kSides || u.type < 0 ||
          u.type >= static_cast<int>(meta.types.size()) || left_out(u, group_))
        continue;
      const UnitTypeInfo& t = meta.types[u.type];
      UnitConstants& c = unit_[i];
      c.side = u.side;
      c.range = std::max(0.0, t.weapon_range);
      c.range2 = c.range * c.range;
      c.away_speed = kAwaySpeedFraction * std::max(0.0, t.max_speed);
      c.moving_speed = kMovingSpeedFraction * std::max(0.0, t.max_speed);
      c.shots_per_tick = meta.dt > 0 && t.weapon_cooldown > 0 ? meta.dt / t.weapon_cooldown : 0;
      members_[u.side].push_back(static_cast<int>(i));
      ++out_.sides[u.side].units;
    }
  }

  // Every cross-side pair once; ascending indices with a strict < keep the
  // simulator's tie rule (the lower index is the nearer).
  void find_pairs(const Frame& f) {
    FrameScratch& x = scratch_;
    for (int i : members_[0]) {
      if (!f.alive[i]) continue;
      for (int j : members_[1]) {
        if (!f.alive[j]) continue;
        const double dx = f.px[j] - f.px[i], dy = f.py[j] - f.py[i], dz = f.pz[j] - f.pz[i];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 < x.nearest_d2[i]) x.nearest_d2[i] = d2, x.nearest[i] = j;
        if (d2 < x.nearest_d2[j]) x.nearest_d2[j] = d2, x.nearest[j] = i;
        const bool i_hits = d2 <= unit_[i].range2, j_hits = d2 <= unit_[j].range2;
        if (!i_hits && !j_hits) continue;
        const double d = std::sqrt(d2);
        // Coincident units give no direction; they still count as in range.
        const double ux = d > 0 ? dx / d : 0, uy = d > 0 ? dy / d : 0, uz = d > 0 ? dz / d : 0;
        if (i_hits) {
          x.can_hit[i] = 1, x.threatened[j] = 1;
          if (d > 0) add_direction(x.victims[j], -ux, -uy, -uz);
        }
        if (j_hits) {
          x.can_hit[j] = 1, x.threatened[i] = 1;
          if (d > 0) add_direction(x.victims[i], ux, uy, uz);
        }
      }
    }
  }

  // Each living unit's contact, range, retreat and surround terms.
  void tally_units(const Frame& f) {
    const FrameScratch& x = scratch_;
    for (std::size_t i = 0; i < n_; ++i) {
      const int side = unit_[i].side;
      if (side < 0 || !f.alive[i]) continue;
      SideSums& s = sums_[side];
      const VictimSums& v = x.victims[i];
      if (v.count >= 2) {
        const double k = v.count;
        const double m = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z) / k;
        SideSums& attackers = sums_[1 - side];
        ++attackers.surround_n;
        attackers.surround_sum += std::max(0.0, 1 - m);
        attackers.surround_3d_sum +=
            3 * smallest_eigenvalue(v.xx / k, v.yy / k, v.zz / k, v.xy / k, v.xz / k, v.yz / k);
      }
      const int e = x.nearest[i];
      if (e < 0) continue;  // no living enemy: nothing to be near or far from
      ++s.unit_ticks;
      s.possible_shots += unit_[i].shots_per_tick;
      if (x.can_hit[i] || x.threatened[i]) ++s.contact;
      if (x.can_hit[i] && !x.threatened[i]) ++s.outranging;
      const double d = std::sqrt(x.nearest_d2[i]);
      if (unit_[i].range > 0) s.own_sum += d / unit_[i].range, ++s.own_n;
      if (unit_[e].range > 0) s.enemy_sum += d / unit_[e].range, ++s.enemy_n;
      if (!x.can_hit[i] &&
          moving_away(f.vx[i], f.vy[i], f.vz[i], f.px[i] - f.px[e], f.py[i] - f.py[e],
                      f.pz[i] - f.pz[e], d, unit_[i].away_speed))
        ++s.retreat;
    }
  }

  // Each unit's turn and climb from the frame before to this one: the change
  // of its horizontal heading (the angle between its two horizontal
  // velocities, so no wrap-around) and whether its vertical velocity changed
  // sign. A turn of angle a in time t at speed v is a circle of radius v t / a.
  void tally_motion(const Frame& before, const Frame& f) {
    const double dt = (f.tick - before.tick) * replay_.meta.dt;
    if (!(dt > 0)) return;
    for (std::size_t i = 0; i < n_; ++i) {
      const int side = unit_[i].side;
      if (side < 0 || !f.alive[i] || !before.alive[i] || scratch_.nearest[i] < 0) continue;
      SideSums& s = sums_[side];
      s.motion_seconds += dt;
      if (before.vz[i] * f.vz[i] < 0) ++s.climb_reversals;
      const double ax = before.vx[i], ay = before.vy[i], bx = f.vx[i], by = f.vy[i];
      const double moving = unit_[i].moving_speed;
      const double speed = std::hypot(bx, by);
      if (std::hypot(ax, ay) < moving || speed < moving || !(speed > 0)) continue;
      const double rate = std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by)) / dt;
      ++s.turn_n;
      s.turn_rate_sum += rate;
      if (speed < rate * unit_[i].range) ++s.tight_turns;  // radius speed / rate below range
    }
  }

  // Each side's RMS distance from its centroid, and of its altitudes from
  // their mean.
  void tally_spread(const Frame& f, bool first_frame) {
    for (int side = 0; side < kSides; ++side) {
      int alive = 0;
      double cx = 0, cy = 0, cz = 0;
      for (int i : members_[side])
        if (f.alive[i]) ++alive, cx += f.px[i], cy += f.py[i], cz += f.pz[i];
      if (alive < 2) continue;
      cx /= alive, cy /= alive, cz /= alive;
      double sq = 0, sq_z = 0;
      for (int i : members_[side]) {
        if (!f.alive[i]) continue;
        const double dx = f.px[i] - cx, dy = f.py[i] - cy, dz = f.pz[i] - cz;
        sq += dx * dx + dy * dy + dz * dz;
        sq_z += dz * dz;
      }
      const double spread = std::sqrt(sq / alive);
      if (first_frame) out_.sides[side].spread_start = spread;
      ++sums_[side].spread_n;
      sums_[side].spread_sum += spread;
      sums_[side].altitude_spread_sum += std::sqrt(sq_z / alive);
    }
  }

  // The geometry of a shot is the state its target was chosen from (the frame
  // before its tick), and so is the velocity: the move that brought the
  // shooter there. The move made in the shot's own tick says nothing when
  // firing stops the shooter (world.yaml's on_fire: stop).
  void tally_shots() {
    const auto frame_at = [&](int tick) -> const Frame* {
      if (tick < 0 || tick >= static_cast<int>(replay_.frames.size())) return nullptr;
      const Frame& f = replay_.frames[tick];
      return complete(f, n_) ? &f : nullptr;
    };
    for (const Shot& shot : replay_.shots) {
      if (shot.shooter < 0 || shot.shooter >= static_cast<int>(n_)) continue;
      const int side = unit_[shot.shooter].side;
      if (side < 0) continue;
      ++out_.sides[side].shots;
      const Frame* before = frame_at(shot.tick - 1);
      if (!before || shot.target < 0 || shot.target >= static_cast<int>(n_)) continue;
      const int a = shot.shooter, b = shot.target;
      const double ax = before->px[a] - before->px[b], ay = before->py[a] - before->py[b],
                   az = before->pz[a] - before->pz[b];
      const double d = std::sqrt(ax * ax + ay * ay + az * az);
      ++sums_[side].geometry_shots;
      if (moving_away(before->vx[a], before->vy[a], before->vz[a], ax, ay, az, d,
                      unit_[a].away_speed))
        ++sums_[side].away_shots;
      if (moving_across(before->vx[a], before->vy[a], before->vz[a], ax, ay, az, d,
                        unit_[a].away_speed))
        ++sums_[side].across_shots;
    }
  }

  // The metrics from the sums, then the labels from the metrics.
  void finish_side(int side) {
    SideBehaviour& b = out_.sides[side];
    const SideSums& s = sums_[side];
    b.unit_ticks = s.unit_ticks;
    // Capped: the cooldown's carried remainder and short samples can push the
    // raw ratio past 1, which would say nothing more.
    b.fire_rate = s.possible_shots > 0 ? std::min(1.0, b.shots / s.possible_shots)
                                       : (b.shots > 0 ? 1.0 : 0.0);
    b.contact_share = ratio(s.contact, s.unit_ticks);
    b.outranging_share = ratio(s.outranging, s.contact);
    b.shots_moving_away = ratio(s.away_shots, s.geometry_shots);
    b.shots_moving_across = ratio(s.across_shots, s.geometry_shots);
    b.nearest_over_own_range = ratio(s.own_sum, s.own_n);
    b.nearest_over_enemy_range = ratio(s.enemy_sum, s.enemy_n);
    b.retreat_share = ratio(s.retreat, s.unit_ticks);
    b.surround_samples = s.surround_n;
    b.surround = ratio(s.surround_sum, s.surround_n);
    b.surround_3d = ratio(s.surround_3d_sum, s.surround_n);
    b.spread = ratio(s.spread_sum, s.spread_n);
    b.spread_ratio = ratio(b.spread, b.spread_start);
    b.altitude_spread = ratio(s.altitude_spread_sum, s.spread_n);
    b.turn_samples = s.turn_n;
    b.turn_rate = ratio(s.turn_rate_sum, s.turn_n);
    b.tight_turn_share = ratio(s.tight_turns, s.turn_n);
    b.climb_reversals = ratio(60.0 * s.climb_reversals, s.motion_seconds);
    label(b, s);
  }

  static void label(SideBehaviour& b, const SideSums& s) {
    const bool fights = b.fire_rate >= kFightFireRate;
    if (fights && b.shots >= kMinShots && s.contact >= kMinContactTicks &&
        b.shots_moving_away >= kKiteAwayShare && b.outranging_share >= kKiteOutrangingShare)
      b.labels.push_back("kiting");
    if (b.surround_samples >= kMinSurroundSamples && b.surround >= kEnglobeSurround &&
        b.surround_3d >= kEnglobe3d)
      b.labels.push_back("englobing");
    if (fights && b.shots >= kMinShots && s.contact >= kMinContactTicks &&
        b.shots_moving_away < kKiteAwayShare && b.outranging_share >= kStandoffOutrangingShare)
      b.labels.push_back("standoff");
    if (!fights && b.unit_ticks >= kMinUnitTicks && b.retreat_share >= kFleeRetreatShare)
      b.labels.push_back("fleeing");
    if (s.spread_n >= kMinSpreadFrames && b.spread_ratio >= kDisperseRatio)
      b.labels.push_back("dispersing");
    b.label = b.labels.empty() ? "none" : b.labels.front();
  }

  const Replay& replay_;
  TypeGroup group_;
  std::size_t n_;
  std::vector<UnitConstants> unit_;
  std::array<std::vector<int>, kSides> members_;
  std::array<SideSums, kSides> sums_;
  FrameScratch scratch_;
  Behaviour out_;
};

// The unit types a side has, in the metadata's type order (units whose side
// or type is not in the metadata are ignored, as everywhere here).
std::vector<int> side_types(const Metadata& meta, int side) {
  std::vector<int> types;
  for (int t = 0; t < static_cast<int>(meta.types.size()); ++t)
    if (std::any_of(meta.units.begin(), meta.units.end(),
                    [&](const UnitInfo& u) { return u.side == side && u.type == t; }))
      types.push_back(t);
  return types;
}

}  // namespace

std::string behaviour_text(const Behaviour& behaviour, const Metadata& meta, int side) {
  const std::vector<TypeBehaviour>& types = behaviour.types[side];
  if (types.size() < 2) return behaviour.sides[side].label;
  std::string text;
  for (const TypeBehaviour& t : types)
    text += (text.empty() ? "" : ", ") + meta.types[t.type].name + " " + t.behaviour.label;
  return text;
}

// The whole sides in one pass; then, for a side of several types, one pass
// per type with the side's other types left out. A side of one type is its
// own only group, so it costs no second pass.
Behaviour analyse_behaviour(const Replay& replay) {
  Behaviour out = BehaviourPass(replay, TypeGroup{}).run();
  for (int side = 0; side < kSides; ++side) {
    const std::vector<int> types = side_types(replay.meta, side);
    if (types.size() == 1) {
      out.types[side].push_back({types.front(), out.sides[side]});
      continue;
    }
    for (int type : types)
      out.types[side].push_back(
          {type, BehaviourPass(replay, TypeGroup{side, type}).run().sides[side]});
  }
  return out;
}

}  // namespace micro3d::replay
