#include "sim/movement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/lanes.hpp"

namespace micro3d {

namespace {

// Rotates unit heading h toward unit direction u (cos_theta = h . u) by the
// angle whose cosine and sine are given, in the plane they span (when
// exactly reversed, in the horizontal plane, or about x for a vertical
// heading). steer_and_move_all does the same arithmetic on lanes.
void rotate_toward(double& hx, double& hy, double& hz, double ux, double uy, double uz,
                   double cos_theta, double cos_angle, double sin_angle) {
  double px = ux - cos_theta * hx, py = uy - cos_theta * hy, pz = uz - cos_theta * hz;
  double pn2 = px * px + py * py + pz * pz;
  if (pn2 < 1e-20) {
    px = -hy, py = hx, pz = 0;
    pn2 = px * px + py * py;
    if (pn2 < 1e-20) px = 1, py = 0, pz = 0, pn2 = 1;
  }
  const double pinv = 1.0 / std::sqrt(pn2);
  hx = cos_angle * hx + sin_angle * px * pinv;
  hy = cos_angle * hy + sin_angle * py * pinv;
  hz = cos_angle * hz + sin_angle * pz * pinv;
  const double hinv = 1.0 / std::sqrt(hx * hx + hy * hy + hz * hz);
  hx *= hinv, hy *= hinv, hz *= hinv;
}

// A given desired speed in the law's place (kLawSpeed, NaN: the law's own),
// clamped to [0, max_speed]; the lanes select the same way.
double chosen_speed(double law, double given, double max_speed) {
  return given == given ? std::clamp(given, 0.0, max_speed) : law;
}

// The paper's laws; steer_and_move_all does exactly this arithmetic on lanes.
// kGiven: `given` may hold a desired speed (else it is not read). Inlined
// into each caller, so that steer_and_move without a speed is compiled as it
// was before desired speeds existed (out of line, the call cost the
// altitude law's scalar tail 2% of BM_SteerAll/default).
template <bool kGiven>
[[gnu::always_inline]] inline void steer_paper(SkirmishState& s, int i, const MotionLimits& lim,
                                               double fx, double fy, double fz,
                                               const WorldSpec& world, double given) {
  double hx = s.hx[i], hy = s.hy[i], hz = s.hz[i];
  double desired_speed = 0;
  const double fn2 = fx * fx + fy * fy + fz * fz;
  if (fn2 > 0 && std::isfinite(fn2)) {
    const double inv = 1.0 / std::sqrt(fn2);
    const double ux = fx * inv, uy = fy * inv, uz = fz * inv;
    const double cos_theta = std::clamp(hx * ux + hy * uy + hz * uz, -1.0, 1.0);
    desired_speed = lim.max_speed * (1.0 + cos_theta) * 0.5;
    if (cos_theta >= lim.cos_turn) {
      hx = ux, hy = uy, hz = uz;
    } else {
      // Rotate by the turn limit in the plane of heading and desired direction.
      rotate_toward(hx, hy, hz, ux, uy, uz, cos_theta, lim.cos_turn, lim.sin_turn);
    }
  }
  if constexpr (kGiven) desired_speed = chosen_speed(desired_speed, given, lim.max_speed);
  const double speed =
      s.speed[i] + std::clamp(desired_speed - s.speed[i], -lim.speed_step, lim.speed_step);
  const double dt = world.dt;
  const double vz = std::clamp(speed * hz, -lim.climb_rate, lim.climb_rate);
  const double x0 = s.px[i], y0 = s.py[i], z0 = s.pz[i];
  const double x1 = std::clamp(x0 + speed * hx * dt, world.min.x(), world.max.x());
  const double y1 = std::clamp(y0 + speed * hy * dt, world.min.y(), world.max.y());
  const double z1 = std::clamp(z0 + vz * dt, world.min.z(), world.max.z());
  s.px[i] = x1, s.py[i] = y1, s.pz[i] = z1;
  s.vx[i] = (x1 - x0) / dt, s.vy[i] = (y1 - y0) / dt, s.vz[i] = (z1 - z0) / dt;
  s.hx[i] = hx, s.hy[i] = hy, s.hz[i] = hz;
  s.speed[i] = speed;
}

// Any combination of the laws in world.motion, one unit at a time.
template <bool kGiven>
[[gnu::always_inline]] inline void steer_general(SkirmishState& s, int i, const MotionLimits& lim,
                                                 const RateTurn& rate, double fx, double fy,
                                                 double fz, const WorldSpec& world, double given) {
  const MotionRules& rules = world.motion;
  const bool planar = rules.vertical_law == MotionRules::VerticalLaw::kAltitudeTarget;
  double hx = s.hx[i], hy = s.hy[i], hz = s.hz[i];
  if (planar && hz != 0) {  // a heading in the horizontal plane, whatever the start
    const double n = std::sqrt(hx * hx + hy * hy);
    hx = n > 0 ? hx / n : 1.0, hy = n > 0 ? hy / n : 0.0, hz = 0;
  }
  double desired_speed = 0;
  const double fn2 = fx * fx + fy * fy + fz * fz;
  if (fn2 > 0 && std::isfinite(fn2)) {
    const double inv = 1.0 / std::sqrt(fn2);
    // The speed rule compares the heading with the whole field; the heading
    // itself follows the field's horizontal part when altitude is separate.
    desired_speed = lim.max_speed *
                    (1.0 + std::clamp(hx * fx * inv + hy * fy * inv + hz * fz * inv, -1.0, 1.0)) *
                    0.5;
    double ux = fx, uy = fy, uz = planar ? 0.0 : fz;
    const double un2 = ux * ux + uy * uy + uz * uz;
    if (un2 > 0) {
      const double uinv = 1.0 / std::sqrt(un2);
      ux *= uinv, uy *= uinv, uz *= uinv;
      const double cos_theta = std::clamp(hx * ux + hy * uy + hz * uz, -1.0, 1.0);
      // The turn: by the Slerp law a share of theta = acos(cos_theta); by
      // the rate law theta itself within the limit (a snap to the field,
      // which needs no acos), else the limit's angle, unless theta is below
      // it (then a snap). That comparison calls acos only within the
      // certified window above acos_floor, and the rotation by the limit's
      // angle uses its precomputed cosine and sine: the bits of computing
      // each here, for the lanes do the same.
      if (rules.turn_law == MotionRules::TurnLaw::kSlerp) {
        const double theta = std::acos(cos_theta);
        const double angle = std::min(1.0, lim.turn_fraction) * theta;
        if (angle >= theta) {
          hx = ux, hy = uy, hz = uz;
        } else if (angle > 0) {
          rotate_toward(hx, hy, hz, ux, uy, uz, cos_theta, std::cos(angle), std::sin(angle));
        }
      } else if (cos_theta >= lim.cos_turn ||
                 (cos_theta > rate.acos_floor && rate.angle >= std::acos(cos_theta))) {
        hx = ux, hy = uy, hz = uz;
      } else if (rate.angle > 0) {
        rotate_toward(hx, hy, hz, ux, uy, uz, cos_theta, rate.cos_angle, rate.sin_angle);
      }
    }
  }
  double speed;
  if (rules.speed_law == MotionRules::SpeedLaw::kTopSpeed) {
    // FastEcslent: step toward top / regain, then multiply by regain, clamped
    // (a given desired speed is the top here).
    double top = lim.max_speed;
    if constexpr (kGiven) top = chosen_speed(top, given, lim.max_speed);
    const double aim = top / rules.speed_regain;
    const double stepped =
        s.speed[i] + std::clamp(aim - s.speed[i], -lim.speed_step, lim.speed_step);
    speed = std::clamp(rules.speed_regain * stepped, 0.0, top);
  } else {
    if constexpr (kGiven) desired_speed = chosen_speed(desired_speed, given, lim.max_speed);
    speed = s.speed[i] + std::clamp(desired_speed - s.speed[i], -lim.speed_step, lim.speed_step);
  }
  const double dt = world.dt;
  const double x0 = s.px[i], y0 = s.py[i], z0 = s.pz[i];
  double z1;
  if (planar) {
    // FastEcslent scales F by the living units (1 + the others) before
    // reading its vertical part as an altitude offset.
    const int living = s.alive_count[0] + s.alive_count[1];
    const double aim =
        std::clamp(z0 + rules.altitude_gain * living * fz, rules.altitude_aim_floor, world.max.z());
    z1 = z0 + std::clamp(aim - z0, -lim.climb_rate * dt, lim.climb_rate * dt);
  } else {
    z1 = z0 + std::clamp(speed * hz, -lim.climb_rate, lim.climb_rate) * dt;
  }
  const double x1 = std::clamp(x0 + speed * hx * dt, world.min.x(), world.max.x());
  const double y1 = std::clamp(y0 + speed * hy * dt, world.min.y(), world.max.y());
  // FastEcslent discards its altitude clamp: a unit below the floor stays
  // there until its climb (toward an aim of at least the floor) lifts it.
  if (rules.altitude_clamp == MotionRules::AltitudeClamp::kBox)
    z1 = std::clamp(z1, world.min.z(), world.max.z());
  s.px[i] = x1, s.py[i] = y1, s.pz[i] = z1;
  s.vx[i] = (x1 - x0) / dt, s.vy[i] = (y1 - y0) / dt, s.vz[i] = (z1 - z0) / dt;
  s.hx[i] = hx, s.hy[i] = hy, s.hz[i] = hz;
  s.speed[i] = speed;
}

// One unit by whichever laws world.motion names.
template <bool kGiven>
void steer_one(SkirmishState& s, int i, const MotionLimits& lim, const RateTurn& rate, double fx,
               double fy, double fz, const WorldSpec& world, double given) {
  if (world.motion.is_paper_default())
    steer_paper<kGiven>(s, i, lim, fx, fy, fz, world, given);
  else
    steer_general<kGiven>(s, i, lim, rate, fx, fy, fz, world, given);
}

}  // namespace

double law_desired_speed(const SkirmishState& s, int i, double max_speed, double fx, double fy,
                         double fz, const WorldSpec& world) {
  // steer_paper's and steer_general's expressions, operation for operation.
  const MotionRules& rules = world.motion;
  const bool paper = rules.is_paper_default();
  if (!paper && rules.speed_law == MotionRules::SpeedLaw::kTopSpeed) return max_speed;
  double hx = s.hx[i], hy = s.hy[i], hz = s.hz[i];
  const double fn2 = fx * fx + fy * fy + fz * fz;
  if (!(fn2 > 0 && std::isfinite(fn2))) return 0;
  const double inv = 1.0 / std::sqrt(fn2);
  if (paper) {
    const double ux = fx * inv, uy = fy * inv, uz = fz * inv;
    return max_speed * (1.0 + std::clamp(hx * ux + hy * uy + hz * uz, -1.0, 1.0)) * 0.5;
  }
  if (rules.vertical_law == MotionRules::VerticalLaw::kAltitudeTarget && hz != 0) {
    const double n = std::sqrt(hx * hx + hy * hy);
    hx = n > 0 ? hx / n : 1.0, hy = n > 0 ? hy / n : 0.0, hz = 0;
  }
  return max_speed * (1.0 + std::clamp(hx * fx * inv + hy * fy * inv + hz * fz * inv, -1.0, 1.0)) *
         0.5;
}

void steer_and_move(SkirmishState& s, int i, const MotionLimits& lim, double fx, double fy,
                    double fz, const WorldSpec& world) {
  steer_one<false>(s, i, lim, rate_turn_of(lim), fx, fy, fz, world, kLawSpeed);
}

void steer_and_move(SkirmishState& s, int i, const MotionLimits& lim, double fx, double fy,
                    double fz, const WorldSpec& world, double desired_speed) {
  steer_one<true>(s, i, lim, rate_turn_of(lim), fx, fy, fz, world, desired_speed);
}

namespace {

// A cosine c_lo below cos_turn such that std::acos(c) > angle for every
// c <= c_lo, so the lanes' test `angle >= acos(cos_theta)` is false there
// without calling acos. The argument needs no monotonicity of the library's
// acos at the last bit, only its documented error of at most one ulp (glibc's
// acos is the IBM correctly rounded one; its manual lists no error) and the
// true acos's decrease: for c <= c_lo, acos(c) >= acos(c_lo) exactly, and the
// check below keeps std::acos(c_lo) kAcosMargin above the angle, a million
// ulps of any angle up to pi, so two roundings cannot close the gap.
// kAcosWindow makes the window of cosines that still call acos about 1e-9
// wide: fields that close to the turn limit are one in 10^9 of random ones.
constexpr double kAcosWindow = 1e-9;
constexpr double kAcosMargin = 1e-12;

double certified_acos_floor(double cos_turn, double angle) {
  const double lo = cos_turn - kAcosWindow;
  if (!(lo > -1.0) || !std::isfinite(angle)) return -std::numeric_limits<double>::infinity();
  return std::acos(lo) >= angle + kAcosMargin ? lo : -std::numeric_limits<double>::infinity();
}

}  // namespace

RateTurn rate_turn_of(const MotionLimits& limits) {
  // steer_general's angle and the lanes' bits come from these expressions.
  RateTurn r;
  r.angle = std::atan2(limits.sin_turn, limits.cos_turn);
  r.cos_angle = std::cos(r.angle);
  r.sin_angle = std::sin(r.angle);
  r.acos_floor = certified_acos_floor(limits.cos_turn, r.angle);
  return r;
}

void MotionTable::assign(const std::vector<MotionLimits>& limits) {
  const std::size_t n = limits.size();
  for (auto* v : {&max_speed, &speed_step, &cos_turn, &sin_turn, &climb_rate, &turn_fraction,
                  &rate_angle, &cos_rate_angle, &sin_rate_angle, &acos_floor})
    v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    max_speed[i] = limits[i].max_speed;
    speed_step[i] = limits[i].speed_step;
    cos_turn[i] = limits[i].cos_turn;
    sin_turn[i] = limits[i].sin_turn;
    climb_rate[i] = limits[i].climb_rate;
    turn_fraction[i] = limits[i].turn_fraction;
    const RateTurn r = rate_turn_of(limits[i]);
    rate_angle[i] = r.angle;
    cos_rate_angle[i] = r.cos_angle;
    sin_rate_angle[i] = r.sin_angle;
    acos_floor[i] = r.acos_floor;
  }
}

MotionLimits MotionTable::at(int i) const {
  return {max_speed[i], speed_step[i], cos_turn[i], sin_turn[i], climb_rate[i], turn_fraction[i]};
}

RateTurn MotionTable::rate_turn(int i) const {
  return {rate_angle[i], cos_rate_angle[i], sin_rate_angle[i], acos_floor[i]};
}

namespace {

// chosen_speed on V's lanes, for units i, i + 1, ...
template <typename V>
V chosen_speed_lanes(V law, const double* given_all, const MotionTable& lim, int i) {
  const V given = lanes::load_as<V>(given_all + i);
  return given == given ? lanes::clamp(given, V{}, lanes::load_as<V>(&lim.max_speed[i])) : law;
}

// rotate_toward on V's lanes: heading h rotated toward u by the angle of
// (cos_angle, sin_angle), as (tx, ty, tz), with the scalar code's operations
// lane by lane (both branches computed, then selected).
template <typename V>
inline void rotate_toward_lanes(V hx, V hy, V hz, V ux, V uy, V uz, V cos_theta, V cos_angle,
                                V sin_angle, V& tx, V& ty, V& tz) {
  const V one = lanes::splat_as<V>(1.0), zero{}, tiny = lanes::splat_as<V>(1e-20);
  V px = ux - cos_theta * hx, py = uy - cos_theta * hy, pz = uz - cos_theta * hz;
  V pn2 = px * px + py * py + pz * pz;
  const auto reversed = pn2 < tiny;
  px = reversed ? -hy : px, py = reversed ? hx : py, pz = reversed ? zero : pz;
  pn2 = reversed ? px * px + py * py : pn2;
  const auto vertical = reversed & (pn2 < tiny);
  px = vertical ? one : px, py = vertical ? zero : py, pz = vertical ? zero : pz;
  pn2 = vertical ? one : pn2;
  const V pinv = one / lanes::sqrt(pn2);
  tx = cos_angle * hx + sin_angle * px * pinv;
  ty = cos_angle * hy + sin_angle * py * pinv;
  tz = cos_angle * hz + sin_angle * pz * pinv;
  const V hinv = one / lanes::sqrt(tx * tx + ty * ty + tz * tz);
  tx *= hinv, ty *= hinv, tz *= hinv;
}

// steer_paper on V's lanes (Lanes or Wide) for units i, i + 1, ...: each
// branch is computed for every lane, then selected, with the scalar code's
// operations lane by lane, so the same bits at either width.
// kGiven: given_all holds a desired speed per unit (NaN: the law's).
template <typename V, bool kGiven>
void steer_paper_lanes(SkirmishState& s, const MotionTable& lim, const double* fx_all,
                       const double* fy_all, const double* fz_all, const double* given_all,
                       const WorldSpec& world, int i) {
  using lanes::clamp;
  using lanes::load_as;
  using lanes::splat_as;
  using lanes::store;
  constexpr int kWidth = static_cast<int>(sizeof(V) / sizeof(double));
  const V one = splat_as<V>(1.0), zero{};
  const V inf = splat_as<V>(std::numeric_limits<double>::infinity());
  const V dt = splat_as<V>(world.dt);
  V alive_lanes{};
  for (int k = 0; k < kWidth; ++k) alive_lanes[k] = s.alive[i + k];
  const auto alive = alive_lanes != zero;
  const V fx = load_as<V>(fx_all + i), fy = load_as<V>(fy_all + i), fz = load_as<V>(fz_all + i);
  const V hx0 = load_as<V>(&s.hx[i]), hy0 = load_as<V>(&s.hy[i]), hz0 = load_as<V>(&s.hz[i]);
  const V cos_turn = load_as<V>(&lim.cos_turn[i]), sin_turn = load_as<V>(&lim.sin_turn[i]);
  const V fn2 = fx * fx + fy * fy + fz * fz;
  const auto steering = (fn2 > zero) & (fn2 < inf);
  const V inv = one / lanes::sqrt(fn2);
  const V ux = fx * inv, uy = fy * inv, uz = fz * inv;
  const V cos_theta = clamp(hx0 * ux + hy0 * uy + hz0 * uz, -one, one);
  V desired = steering ? load_as<V>(&lim.max_speed[i]) * (one + cos_theta) * 0.5 : zero;
  if constexpr (kGiven) desired = chosen_speed_lanes(desired, given_all, lim, i);
  V tx, ty, tz;
  rotate_toward_lanes(hx0, hy0, hz0, ux, uy, uz, cos_theta, cos_turn, sin_turn, tx, ty, tz);
  const auto aligned = cos_theta >= cos_turn;
  const V hx = steering ? (aligned ? ux : tx) : hx0;
  const V hy = steering ? (aligned ? uy : ty) : hy0;
  const V hz = steering ? (aligned ? uz : tz) : hz0;
  const V speed0 = load_as<V>(&s.speed[i]), step = load_as<V>(&lim.speed_step[i]);
  const V speed = speed0 + clamp(desired - speed0, -step, step);
  const V climb = load_as<V>(&lim.climb_rate[i]);
  const V vz = clamp(speed * hz, -climb, climb);
  const V x0 = load_as<V>(&s.px[i]), y0 = load_as<V>(&s.py[i]), z0 = load_as<V>(&s.pz[i]);
  const V x1 = clamp(x0 + speed * hx * dt, splat_as<V>(world.min.x()), splat_as<V>(world.max.x()));
  const V y1 = clamp(y0 + speed * hy * dt, splat_as<V>(world.min.y()), splat_as<V>(world.max.y()));
  const V z1 = clamp(z0 + vz * dt, splat_as<V>(world.min.z()), splat_as<V>(world.max.z()));
  store(&s.px[i], alive ? x1 : x0), store(&s.py[i], alive ? y1 : y0),
      store(&s.pz[i], alive ? z1 : z0);
  store(&s.vx[i], alive ? (x1 - x0) / dt : zero);
  store(&s.vy[i], alive ? (y1 - y0) / dt : zero);
  store(&s.vz[i], alive ? (z1 - z0) / dt : zero);
  store(&s.hx[i], alive ? hx : hx0), store(&s.hy[i], alive ? hy : hy0),
      store(&s.hz[i], alive ? hz : hz0);
  store(&s.speed[i], alive ? speed : zero);
}

// The combinations steer_general_lanes computes: every one but the paper's
// own (steer_paper_lanes): either vertical law (FastEcslent's horizontal
// heading and altitude target, configs/, the default; or the 3D heading),
// either speed law and either turn law (top speed and the Slerp turn are
// FastEcslent's profiles'), the altitude clamped to the box or not.
bool has_general_lanes(const MotionRules& rules) {
  return !rules.is_paper_default();
}

// steer_general under has_general_lanes, on V's lanes for units i, i + 1,
// ...: every branch for every lane, then selected, with steer_general's
// operations in its order, so the same bits. Under the rate law its turn
// angle is atan2(sin_turn, cos_turn), a per-unit constant whose cosine and
// sine MotionTable holds; what is left per tick is its test `angle >= theta`
// when the field is farther than cos_turn. That test calls std::acos, as
// steer_general does, on those lanes only, and among them only within about
// 1e-9 of cos_turn (MotionTable::acos_floor): a plain comparison of cosines
// would hold only as far as acos is monotonic and its rounding agrees with
// cos's at the threshold, which the C library does not promise; outside the
// window the answer follows from acos's error bound alone.
// kSlerp: the Slerp turn, a share of theta = acos(cos_theta), with acos, cos
// and sin called lane by lane where steer_general calls them. kTopSpeed:
// FastEcslent's speed law (top speed, regained geometrically). kPlanar: the
// altitude law (a horizontal heading, the altitude toward its aim), else the
// 3D heading with the climb bounded.
template <typename V, bool kGiven, bool kSlerp = false, bool kTopSpeed = false, bool kPlanar = true>
void steer_general_lanes(SkirmishState& s, const MotionTable& lim, const double* fx_all,
                         const double* fy_all, const double* fz_all, const double* given_all,
                         const WorldSpec& world, double lift, int i) {
  using lanes::clamp;
  using lanes::load_as;
  using lanes::splat_as;
  using lanes::store;
  constexpr int kWidth = static_cast<int>(sizeof(V) / sizeof(double));
  const V one = splat_as<V>(1.0), zero{};
  const V inf = splat_as<V>(std::numeric_limits<double>::infinity());
  const V dt = splat_as<V>(world.dt);
  V alive_lanes{};
  for (int k = 0; k < kWidth; ++k) alive_lanes[k] = s.alive[i + k];
  const auto alive = alive_lanes != zero;
  const V fx = load_as<V>(fx_all + i), fy = load_as<V>(fy_all + i), fz = load_as<V>(fz_all + i);
  const V hx0 = load_as<V>(&s.hx[i]), hy0 = load_as<V>(&s.hy[i]), hz0 = load_as<V>(&s.hz[i]);
  // A heading in the horizontal plane, whatever the start (hz == 0, even
  // -0, is kept as it is, as steer_general keeps it). A heading is tilted
  // only before a unit's first move (hz is 0 after it), so the square root
  // and two divisions run only when some lane is.
  const auto tilted = hz0 != zero;
  V hx1 = hx0, hy1 = hy0, hz1 = hz0;
  bool any_tilted = false;
  if constexpr (kPlanar)
    for (int k = 0; k < kWidth; ++k) any_tilted = any_tilted || tilted[k];
  if (any_tilted) {
    const V hn = lanes::sqrt(hx0 * hx0 + hy0 * hy0);
    const auto has_hn = hn > zero;
    hx1 = tilted ? (has_hn ? hx0 / hn : one) : hx0;
    hy1 = tilted ? (has_hn ? hy0 / hn : zero) : hy0;
    hz1 = tilted ? zero : hz0;
  }
  // The desired speed from the angle to the whole field (top speed needs
  // none: steer_general computes it and does not use it).
  const V fn2 = fx * fx + fy * fy + fz * fz;
  const auto steering = (fn2 > zero) & (fn2 < inf);
  V desired{};
  if constexpr (!kTopSpeed) {
    const V inv = one / lanes::sqrt(fn2);
    desired = steering
                  ? load_as<V>(&lim.max_speed[i]) *
                        (one + clamp(hx1 * fx * inv + hy1 * fy * inv + hz1 * fz * inv, -one, one)) *
                        0.5
                  : zero;
    if constexpr (kGiven) desired = chosen_speed_lanes(desired, given_all, lim, i);
  }
  // The heading follows the field's horizontal part under the altitude law
  // (uz: steer_general's 0.0 through the same operations), the whole field
  // under the 3D heading.
  const V uz0 = kPlanar ? zero : fz;
  const V un2 = fx * fx + fy * fy + uz0 * uz0;
  const auto turning = steering & (un2 > zero);
  const V uinv = one / lanes::sqrt(un2);
  const V ux = fx * uinv, uy = fy * uinv, uz = uz0 * uinv;
  const V cos_theta = clamp(hx1 * ux + hy1 * uy + hz1 * uz, -one, one);
  V angle, cos_angle, sin_angle;
  decltype(cos_theta >= cos_theta) snap, rotating;
  if constexpr (kSlerp) {
    // steer_general: angle = min(1, turn_fraction) theta; a snap when that
    // reaches theta, else a rotation by it (cos and sin only there).
    V theta{};
    for (int k = 0; k < kWidth; ++k)
      if (turning[k]) theta[k] = std::acos(cos_theta[k]);
    const V fraction = load_as<V>(&lim.turn_fraction[i]);
    angle = (fraction < one ? fraction : one) * theta;
    snap = angle >= theta;
    rotating = angle > zero;
    cos_angle = one, sin_angle = zero;
    for (int k = 0; k < kWidth; ++k) {
      if (turning[k] && !snap[k] && rotating[k])
        cos_angle[k] = std::cos(angle[k]), sin_angle[k] = std::sin(angle[k]);
    }
  } else {
    angle = load_as<V>(&lim.rate_angle[i]);
    // steer_general: angle = theta when aligned (so angle >= theta), else the
    // rate angle, compared with theta = acos(cos_theta).
    // Below acos_floor the comparison is certainly false (MotionTable), so
    // only fields within about 1e-9 of the limit's cosine call acos.
    snap = cos_theta >= load_as<V>(&lim.cos_turn[i]);
    const auto near_limit = cos_theta > load_as<V>(&lim.acos_floor[i]);
    for (int k = 0; k < kWidth; ++k) {
      if (turning[k] && !snap[k] && near_limit[k])
        snap[k] = angle[k] >= std::acos(cos_theta[k]) ? -1 : 0;
    }
    rotating = angle > zero;
    cos_angle = load_as<V>(&lim.cos_rate_angle[i]);
    sin_angle = load_as<V>(&lim.sin_rate_angle[i]);
  }
  V tx, ty, tz;
  rotate_toward_lanes(hx1, hy1, hz1, ux, uy, uz, cos_theta, cos_angle, sin_angle, tx, ty, tz);
  const V hx = turning ? (snap ? ux : (rotating ? tx : hx1)) : hx1;
  const V hy = turning ? (snap ? uy : (rotating ? ty : hy1)) : hy1;
  const V hz = turning ? (snap ? uz : (rotating ? tz : hz1)) : hz1;
  const V speed0 = load_as<V>(&s.speed[i]), step = load_as<V>(&lim.speed_step[i]);
  V speed;
  if constexpr (kTopSpeed) {
    // steer_general: toward top / regain, then times regain, clamped.
    V top = load_as<V>(&lim.max_speed[i]);
    if constexpr (kGiven) top = chosen_speed_lanes(top, given_all, lim, i);
    const V regain = splat_as<V>(world.motion.speed_regain);
    const V stepped = speed0 + clamp(top / regain - speed0, -step, step);
    speed = clamp(regain * stepped, zero, top);
  } else {
    speed = speed0 + clamp(desired - speed0, -step, step);
  }
  // The altitude moves at the climb rate toward its aim, or along the 3D
  // heading at a bounded climb.
  const V x0 = load_as<V>(&s.px[i]), y0 = load_as<V>(&s.py[i]), z0 = load_as<V>(&s.pz[i]);
  const V climb = load_as<V>(&lim.climb_rate[i]);
  V z1;
  if constexpr (kPlanar) {
    const V aim = clamp(z0 + splat_as<V>(lift) * fz, splat_as<V>(world.motion.altitude_aim_floor),
                        splat_as<V>(world.max.z()));
    z1 = z0 + clamp(aim - z0, -climb * dt, climb * dt);
  } else {
    z1 = z0 + clamp(speed * hz, -climb, climb) * dt;
  }
  const V x1 = clamp(x0 + speed * hx * dt, splat_as<V>(world.min.x()), splat_as<V>(world.max.x()));
  const V y1 = clamp(y0 + speed * hy * dt, splat_as<V>(world.min.y()), splat_as<V>(world.max.y()));
  if (world.motion.altitude_clamp == MotionRules::AltitudeClamp::kBox)
    z1 = clamp(z1, splat_as<V>(world.min.z()), splat_as<V>(world.max.z()));
  store(&s.px[i], alive ? x1 : x0), store(&s.py[i], alive ? y1 : y0),
      store(&s.pz[i], alive ? z1 : z0);
  store(&s.vx[i], alive ? (x1 - x0) / dt : zero);
  store(&s.vy[i], alive ? (y1 - y0) / dt : zero);
  store(&s.vz[i], alive ? (z1 - z0) / dt : zero);
  store(&s.hx[i], alive ? hx : hx0), store(&s.hy[i], alive ? hy : hy0),
      store(&s.hz[i], alive ? hz : hz0);
  store(&s.speed[i], alive ? speed : zero);
}

// The general laws' lane groups; returns the first unit left for the
// scalar tail. Out of line, so that steer_and_move_all's paper loops compile
// as they did before it (with this inlined, BM_SteerAll/default ran 6% slower).
template <bool kGiven, bool kSlerp = false, bool kTopSpeed = false, bool kPlanar = true>
[[gnu::noinline]] int steer_general_groups(SkirmishState& s, const MotionTable& lim,
                                           const double* fx, const double* fy, const double* fz,
                                           const double* given, const WorldSpec& world) {
  const int n = s.unit_count;
  // steer_general's gain x living, one product per tick (the same bits).
  const int living = s.alive_count[0] + s.alive_count[1];
  const double lift = world.motion.altitude_gain * living;
  int i = 0;
  for (; i + lanes::kWideWidth <= n; i += lanes::kWideWidth)
    steer_general_lanes<lanes::Wide, kGiven, kSlerp, kTopSpeed, kPlanar>(s, lim, fx, fy, fz, given,
                                                                         world, lift, i);
  for (; i + lanes::kWidth <= n; i += lanes::kWidth)
    steer_general_lanes<lanes::Lanes, kGiven, kSlerp, kTopSpeed, kPlanar>(s, lim, fx, fy, fz, given,
                                                                          world, lift, i);
  return i;
}

// One instantiation per combination of the laws, each out of line (the
// default's, <kGiven, false, false, true>, is the loop as it was).
template <bool kGiven, bool kPlanar>
int steer_general_laws(SkirmishState& s, const MotionTable& lim, const double* fx, const double* fy,
                       const double* fz, const double* given, const WorldSpec& world) {
  const bool slerp = world.motion.turn_law == MotionRules::TurnLaw::kSlerp;
  const bool top = world.motion.speed_law == MotionRules::SpeedLaw::kTopSpeed;
  if (slerp && top)
    return steer_general_groups<kGiven, true, true, kPlanar>(s, lim, fx, fy, fz, given, world);
  if (slerp)
    return steer_general_groups<kGiven, true, false, kPlanar>(s, lim, fx, fy, fz, given, world);
  if (top)
    return steer_general_groups<kGiven, false, true, kPlanar>(s, lim, fx, fy, fz, given, world);
  return steer_general_groups<kGiven, false, false, kPlanar>(s, lim, fx, fy, fz, given, world);
}

template <bool kGiven>
int steer_general_all(SkirmishState& s, const MotionTable& lim, const double* fx, const double* fy,
                      const double* fz, const double* given, const WorldSpec& world) {
  if (world.motion.vertical_law == MotionRules::VerticalLaw::kAltitudeTarget)
    return steer_general_laws<kGiven, true>(s, lim, fx, fy, fz, given, world);
  return steer_general_laws<kGiven, false>(s, lim, fx, fy, fz, given, world);
}

// steer_and_move_all's loops with given desired speeds. Out of line and
// apart from steer_and_move_all's own, which stay as they were compiled
// before desired speeds existed: with one template for both inlined there,
// BM_SteerAll/paper_words ran 15% slower.
[[gnu::noinline]] void move_all_given(SkirmishState& s, const MotionTable& lim, const double* fx,
                                      const double* fy, const double* fz, const double* given,
                                      const WorldSpec& world) {
  const int n = s.unit_count;
  const int lane_end = world.motion.is_paper_default() ? n : 0;
  int i = 0;
  for (; i + lanes::kWideWidth <= lane_end; i += lanes::kWideWidth)
    steer_paper_lanes<lanes::Wide, true>(s, lim, fx, fy, fz, given, world, i);
  for (; i + lanes::kWidth <= lane_end; i += lanes::kWidth)
    steer_paper_lanes<lanes::Lanes, true>(s, lim, fx, fy, fz, given, world, i);
  if (has_general_lanes(world.motion))
    i = steer_general_all<true>(s, lim, fx, fy, fz, given, world);
  for (; i < n; ++i) {
    if (!s.alive[i]) {
      s.vx[i] = s.vy[i] = s.vz[i] = s.speed[i] = 0;
      continue;
    }
    steer_one<true>(s, i, lim.at(i), lim.rate_turn(i), fx[i], fy[i], fz[i], world, given[i]);
  }
}

}  // namespace

void steer_and_move_all(SkirmishState& s, const MotionTable& lim, const std::vector<double>& fx_all,
                        const std::vector<double>& fy_all, const std::vector<double>& fz_all,
                        const WorldSpec& world, const double* desired_speed) {
  if (desired_speed) {
    move_all_given(s, lim, fx_all.data(), fy_all.data(), fz_all.data(), desired_speed, world);
    return;
  }
  const int n = s.unit_count;
  // Two combinations of the laws have a lane version; the others, and the
  // units past the last whole group of four, go unit by unit (move_all_given
  // does the same with given speeds).
  const int lane_end = world.motion.is_paper_default() ? n : 0;
  int i = 0;
  for (; i + lanes::kWideWidth <= lane_end; i += lanes::kWideWidth)
    steer_paper_lanes<lanes::Wide, false>(s, lim, fx_all.data(), fy_all.data(), fz_all.data(),
                                          nullptr, world, i);
  for (; i + lanes::kWidth <= lane_end; i += lanes::kWidth)
    steer_paper_lanes<lanes::Lanes, false>(s, lim, fx_all.data(), fy_all.data(), fz_all.data(),
                                           nullptr, world, i);
  if (has_general_lanes(world.motion))
    i = steer_general_all<false>(s, lim, fx_all.data(), fy_all.data(), fz_all.data(), nullptr,
                                 world);
  for (; i < n; ++i) {
    if (!s.alive[i]) {
      s.vx[i] = s.vy[i] = s.vz[i] = s.speed[i] = 0;
      continue;
    }
    steer_one<false>(s, i, lim.at(i), lim.rate_turn(i), fx_all[i], fy_all[i], fz_all[i], world,
                     kLawSpeed);
  }
}

}  // namespace micro3d
