#pragma once
// What one picture shows, already interpolated to its moment: units, trails,
// shot tracers, influence-map targets. Built from a replay by playback.hpp;
// drawn by the GL scene (3D) and the overlay (2D).
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "render/meshes.hpp"

namespace micro3d::render {

struct UnitDraw {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();  // unit length
  int side = 0;
  int type = 0;                     // index into the replay's unit types
  UnitMesh mesh = UnitMesh::kDart;  // its type's (render/style.hpp, unit_type_looks)
  double size = 40;                 // world units, nose to tail
  double hp_fraction = 1;
  bool alive = true;
  double since_death = -1;  // game seconds since it died (dead units only)
  double reach = 0;         // its weapon's range (world units)
  double cooldown = 0;      // remaining fraction of its weapon's cooldown, 0 (ready) .. 1
  double alpha = 1;         // opacity: below 1 for a ghost comparison's second replay
};

struct TrailDraw {
  int side = 0;
  double alpha = 1;                     // its unit's
  std::vector<Eigen::Vector3d> points;  // oldest first, ending at the unit
};

struct TracerDraw {
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  int side = 0;
  double age = 0;  // 0 just fired .. 1 faded
};

struct SceneFrame {
  std::vector<UnitDraw> units;
  std::vector<TrailDraw> trails;
  std::vector<TracerDraw> tracers;
  std::array<std::optional<Eigen::Vector3d>, 2> im_targets;
};

struct WorldBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Ones();
};

}  // namespace micro3d::render
