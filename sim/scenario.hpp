#pragma once
// Scenarios (configs/scenarios.yaml): groups of units placed at random in a
// ball (clump) or a spherical shell (cloud), drawn from a seed.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/unit_type.hpp"

namespace micro3d {

inline constexpr int kSideCount = 2;
// Side 0 is the player (the controller under test, vultures in the paper's
// first experiment); side 1 is the opponent.
enum Side : int { kPlayer = 0, kOpponent = 1 };

enum class Shape {
  kClump,  // uniform in the ball of `radius` around `center`
  kCloud,  // uniform in the shell radius +/- shell_half_width around `center`
  kCube,   // uniform in the cube of half-side `half_side` around `center` (FastEcslent's Clump)
  // FastEcslent's Spread: radius an integer uniform in radius - t + 1 ..
  // radius + t, direction the normalised integer vector whose coordinates
  // are uniform in -t + 1 .. t (t = shell_half_width, an integer); the zero
  // vector leaves the unit at the centre, as there.
  kSpread,
};

struct GroupSpec {
  int side = kPlayer;
  int unit_type = -1;  // index into the unit catalog
  int count = 0;
  Shape shape = Shape::kClump;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
  double shell_half_width = 0;  // clouds and spreads
  double half_side = 0;         // cubes only
  // Clouds and spreads: centred on `center` (the paper), or on the point of
  // altitude 0 below it (FastEcslent's Spread ignores its centre and uses the
  // world's origin, 400 below its clumps).
  bool centre_on_ground = false;
  bool random_heading = true;  // otherwise `heading`
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();
};

struct ScenarioSpec {
  std::string name;
  std::vector<GroupSpec> groups;
};

struct UnitPlacement {
  int side = kPlayer;
  int unit_type = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();  // unit length
};

// Places every unit of `scenario`, side 0 first, then side 1, each side's
// groups in file order. The same (scenario, seed) always gives the same units.
// The unit types of `side` in `scenario`, in order of their first group
// (its composition), and the number of units of each.
struct SideComposition {
  std::vector<int> types;
  std::vector<int> counts;
};
SideComposition side_composition(const ScenarioSpec& scenario, int side);

std::vector<UnitPlacement> place_units(const ScenarioSpec& scenario, std::uint64_t seed);

}  // namespace micro3d
