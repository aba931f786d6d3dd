#include "sim/movement.hpp"

#include <algorithm>
#include <cmath>

namespace micro3d {

void steer_and_move(SkirmishState& s, int i, const MotionLimits& lim, double fx, double fy,
                    double fz, const WorldSpec& world) {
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
      double px = ux - cos_theta * hx, py = uy - cos_theta * hy, pz = uz - cos_theta * hz;
      double pn2 = px * px + py * py + pz * pz;
      if (pn2 < 1e-20) {
        // Exactly reversed: turn in the horizontal plane (or about x if vertical).
        px = -hy, py = hx, pz = 0;
        pn2 = px * px + py * py;
        if (pn2 < 1e-20) px = 1, py = 0, pz = 0, pn2 = 1;
      }
      const double pinv = 1.0 / std::sqrt(pn2);
      hx = lim.cos_turn * hx + lim.sin_turn * px * pinv;
      hy = lim.cos_turn * hy + lim.sin_turn * py * pinv;
      hz = lim.cos_turn * hz + lim.sin_turn * pz * pinv;
      const double hinv = 1.0 / std::sqrt(hx * hx + hy * hy + hz * hz);
      hx *= hinv, hy *= hinv, hz *= hinv;
    }
  }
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

}  // namespace micro3d
