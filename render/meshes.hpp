#pragma once
// Unit meshes as flat-shaded triangles (position, normal per vertex), in a
// unit's own frame: +x forward, +y left, +z up, about one unit long.
#include <vector>

#include "base/enum_names.hpp"

namespace micro3d::render {

struct MeshVertex {
  float position[3];
  float normal[3];
};

// "dart": a swept arrowhead (the fast flyer); "diamond": a stout octahedron.
enum class UnitMesh { kDart, kDiamond };
inline constexpr EnumNames<UnitMesh, 2> kUnitMeshNames{
    {{UnitMesh::kDart, "dart"}, {UnitMesh::kDiamond, "diamond"}}};

std::vector<MeshVertex> unit_mesh(UnitMesh mesh);

}  // namespace micro3d::render
