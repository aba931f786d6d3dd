#pragma once
// Antialiased lines without multisampling. Each segment is a screen-space
// quad one pixel wide plus a pixel of falloff on each side, expanded in the
// vertex shader from its two world-space ends (clipped at the near plane
// first), its alpha fading with the distance in pixels from the centre line.
// Why: on llvmpipe any multisampled framebuffer costs about as much as the
// whole rest of a frame (the resolve is a full-screen pass of its own; two
// samples cost what four do), while these quads cost only the few pixels
// they cover. docs/PERFORMANCE.md has the measurements.
//
// The same expansion draws each unit's silhouette edges, instanced, just
// before the solid meshes: the solid covers the inner half, leaving a soft
// fringe around the silhouette where multisampling would have blended the
// mesh into what lies behind. An edge between two faces both turned to the
// camera, or both away, is inside the silhouette (the solid covers it) and
// is collapsed off screen in the vertex shader: llvmpipe then spends no
// pixels on it.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/meshes.hpp"
#include "render/style.hpp"

namespace micro3d::render {

// Shader sources. kWideLineVertex and kMeshEdgeVertex feed kWideLineFragment.
extern const std::string kWideLineVertex;
extern const std::string kMeshEdgeVertex;
extern const char* const kWideLineFragment;

// Half the opaque core's width and the reach of a quad from its centre line,
// in pixels (u_half_width, u_reach).
inline constexpr float kLineHalfWidth = 0.5f;
inline constexpr float kLineReach = 1.0f;

// One world-space segment: six vertices (two triangles) of kWideLineFloats
// floats: from (3), to (3), colour at this end (4), corner (2: which end,
// which side).
inline constexpr int kWideLineFloats = 12;
void push_wide_line(std::vector<float>& out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Rgb& c, double alpha_a, double alpha_b);

// A mesh's distinct edges as six vertices each of kMeshEdgeFloats floats:
// from (3), to (3) in the mesh's own frame, corner (2), and the outward
// normals of the edge's two faces (3 and 3; the same twice for an edge of
// one face, which is then always drawn).
inline constexpr int kMeshEdgeFloats = 14;
std::vector<float> mesh_edge_vertices(const std::vector<MeshVertex>& triangles);

}  // namespace micro3d::render
