#include "render/meshes.hpp"

#include <Eigen/Geometry>
#include <array>

namespace micro3d::render {
namespace {

using V = Eigen::Vector3f;

// Flat-shaded triangles with outward normals, whatever the winding given,
// wound counter-clockwise seen from outside (so that back faces can be
// culled: the lit pass and the shadows draw only the faces turned to the
// camera).
std::vector<MeshVertex> faces(const std::vector<std::array<V, 3>>& triangles) {
  V centre = V::Zero();
  for (const auto& t : triangles) centre += (t[0] + t[1] + t[2]) / 3.0f;
  centre /= static_cast<float>(triangles.size());
  std::vector<MeshVertex> out;
  for (const auto& t : triangles) {
    V n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    std::array<V, 3> wound = t;
    if (n.dot((t[0] + t[1] + t[2]) / 3.0f - centre) < 0) n = -n, std::swap(wound[1], wound[2]);
    for (const V& p : wound) out.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}});
  }
  return out;
}

std::vector<MeshVertex> dart() {
  const V nose(0.6f, 0, 0), left(-0.4f, 0.45f, 0), right(-0.4f, -0.45f, 0), top(-0.25f, 0, 0.16f),
      bottom(-0.25f, 0, -0.08f), tail(-0.45f, 0, 0);
  return faces({{nose, left, top},
                {nose, top, right},
                {nose, bottom, left},
                {nose, right, bottom},
                {left, tail, top},
                {top, tail, right},
                {left, bottom, tail},
                {tail, bottom, right}});
}

std::vector<MeshVertex> diamond() {
  const V front(0.5f, 0, 0), back(-0.5f, 0, 0), left(0, 0.35f, 0), right(0, -0.35f, 0),
      up(0, 0, 0.35f), down(0, 0, -0.35f);
  return faces({{front, left, up},
                {front, up, right},
                {front, down, left},
                {front, right, down},
                {back, up, left},
                {back, right, up},
                {back, left, down},
                {back, down, right}});
}

}  // namespace

std::vector<MeshVertex> unit_mesh(UnitMesh mesh) {
  return mesh == UnitMesh::kDart ? dart() : diamond();
}

}  // namespace micro3d::render
