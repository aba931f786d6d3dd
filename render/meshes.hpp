#pragma once
// Unit meshes as flat-shaded triangles (position, normal per vertex), in a
// unit's own frame: +x forward, +y left, +z up, about one unit long.
#include <string>
#include <vector>

namespace micro3d::render {

struct MeshVertex {
  float position[3];
  float normal[3];
};

// "dart": a swept arrowhead (the fast flyer); "diamond": a stout octahedron.
// Throws BadInput for another name.
std::vector<MeshVertex> unit_mesh(const std::string& name);

}  // namespace micro3d::render
