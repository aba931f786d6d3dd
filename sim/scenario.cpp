#include "sim/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "base/rng.hpp"

namespace micro3d {
namespace {

// Uniform in the unit ball by rejection from the cube: exact and portable.
Eigen::Vector3d in_unit_ball(Rng& rng) {
  for (;;) {
    const Eigen::Vector3d p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (p.squaredNorm() <= 1.0) return p;
  }
}

Eigen::Vector3d on_unit_sphere(Rng& rng) {
  for (;;) {
    const Eigen::Vector3d p = in_unit_ball(rng);
    const double n2 = p.squaredNorm();
    if (n2 > 1e-12) return p / std::sqrt(n2);
  }
}

// An integer uniform in -t + 1 .. t, as FastEcslent's t - random() % (2 t).
double lattice_step(Rng& rng, int t) {
  return static_cast<double>(t) - static_cast<double>(rng.below(2 * static_cast<std::uint64_t>(t)));
}

Eigen::Vector3d place_one(const GroupSpec& g, Rng& rng) {
  if (g.shape == Shape::kClump) return g.center + g.radius * in_unit_ball(rng);
  if (g.shape == Shape::kCube) {
    const double h = g.half_side;
    return g.center + Eigen::Vector3d(rng.uniform(-h, h), rng.uniform(-h, h), rng.uniform(-h, h));
  }
  Eigen::Vector3d centre = g.center;
  if (g.centre_on_ground) centre.z() = 0;
  if (g.shape == Shape::kSpread) {
    const int t = static_cast<int>(g.shell_half_width);
    const double r = g.radius + lattice_step(rng, t);
    Eigen::Vector3d v;
    for (int a = 0; a < 3; ++a) v[a] = lattice_step(rng, t);
    const double n = v.norm();
    return n > 0 ? Eigen::Vector3d(centre + r * (v / n)) : centre;
  }
  // Uniform in the shell's volume: radius with density proportional to r^2.
  const double lo = std::max(0.0, g.radius - g.shell_half_width);
  const double hi = g.radius + g.shell_half_width;
  const double u = rng.uniform();
  const double r = std::cbrt(lo * lo * lo + u * (hi * hi * hi - lo * lo * lo));
  return centre + r * on_unit_sphere(rng);
}

}  // namespace

SideComposition side_composition(const ScenarioSpec& scenario, int side) {
  SideComposition c;
  for (const GroupSpec& g : scenario.groups) {
    if (g.side != side) continue;
    const auto it = std::find(c.types.begin(), c.types.end(), g.unit_type);
    if (it == c.types.end()) {
      c.types.push_back(g.unit_type);
      c.counts.push_back(g.count);
    } else {
      c.counts[it - c.types.begin()] += g.count;
    }
  }
  return c;
}

std::vector<UnitPlacement> place_units(const ScenarioSpec& scenario, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<UnitPlacement> units;
  for (int side = 0; side < kSideCount; ++side) {
    for (const GroupSpec& g : scenario.groups) {
      if (g.side != side) continue;
      for (int k = 0; k < g.count; ++k) {
        UnitPlacement u;
        u.side = side;
        u.unit_type = g.unit_type;
        u.position = place_one(g, rng);
        u.heading = g.random_heading ? on_unit_sphere(rng) : g.heading.normalized();
        units.push_back(u);
      }
    }
  }
  return units;
}

}  // namespace micro3d
