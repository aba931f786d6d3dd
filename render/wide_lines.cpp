// Antialiased screen-space line quads (design in wide_lines.hpp).
#include "render/wide_lines.hpp"

#include <array>
#include <cmath>
#include <string>

#include "render/instance_frame_glsl.hpp"

namespace micro3d::render {
namespace {

// The expansion both vertex shaders share. `corner`: x 0 at `from`, 1 at
// `to`; y -1 or +1, the side. noperspective: the distance across is linear
// on screen, where the quad was laid out.
const char* const kExpand = R"(#version 330 core
uniform mat4 u_view_projection;
uniform vec2 u_half_viewport;  // the viewport's width and height over 2, pixels
uniform float u_reach;         // from the centre line to the quad's side, pixels
noperspective out float v_across;
vec4 wide_line_vertex(vec3 from, vec3 to, vec2 corner) {
  vec4 a = u_view_projection * vec4(from, 1.0);
  vec4 b = u_view_projection * vec4(to, 1.0);
  // Clipped at the near plane (z = -w) before the divide, so a segment that
  // passes behind the eye still projects where its visible part is.
  float da = a.z + a.w, db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return vec4(2.0, 2.0, 2.0, 1.0);  // wholly behind: off screen
  if (da < 0.0) a = mix(a, b, da / (da - db));
  if (db < 0.0) b = mix(b, a, db / (db - da));
  vec2 d = b.xy / b.w * u_half_viewport - a.xy / a.w * u_half_viewport;
  float len = length(d);
  vec2 along = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-along.y, along.x);
  vec4 p = corner.x < 0.5 ? a : b;
  p.xy += normal * (corner.y * u_reach) / u_half_viewport * p.w;
  v_across = corner.y * u_reach;
  return p;
}
)";

// The six corners of a segment's quad: two triangles.
constexpr std::array<std::array<float, 2>, 6> kCorners{
    {{0, -1}, {1, -1}, {1, 1}, {0, -1}, {1, 1}, {0, 1}}};

}  // namespace

const std::string kWideLineVertex = std::string(kExpand) + R"(
layout(location = 0) in vec3 a_from;
layout(location = 1) in vec3 a_to;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in vec2 a_corner;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = wide_line_vertex(a_from, a_to, a_corner);
}
)";

// The mesh's own frame to the world exactly as kMeshVertex places it.
const std::string kMeshEdgeVertex = std::string(kExpand) + kInstanceFrameGlsl + R"(
layout(location = 0) in vec3 a_from;
layout(location = 1) in vec3 a_to;
layout(location = 2) in vec2 a_corner;
layout(location = 3) in vec3 i_position;
layout(location = 4) in vec3 i_heading;
layout(location = 5) in vec4 i_colour;
layout(location = 6) in float i_size;
layout(location = 7) in vec3 a_normal_a;
layout(location = 8) in vec3 a_normal_b;
uniform float u_shade;  // the fringe's brightness against the side colour
uniform vec3 u_eye;
out vec4 v_colour;
void main() {
  InstanceFrame f = instance_frame(i_heading);
  v_colour = vec4(min(i_colour.rgb * u_shade, vec3(1.0)), i_colour.a);
  vec3 from = in_frame(f, i_position, a_from * i_size), to = in_frame(f, i_position, a_to * i_size);
  // On the silhouette only: one face towards the eye, the other away.
  vec3 eye = u_eye - 0.5 * (from + to);
  float a = dot(in_frame(f, vec3(0.0), a_normal_a), eye);
  float b = dot(in_frame(f, vec3(0.0), a_normal_b), eye);
  if (a * b > 0.0 && a_normal_a != a_normal_b) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // off screen: no pixels
    v_across = 0.0;
    return;
  }
  gl_Position = wide_line_vertex(from, to, a_corner);
}
)";

// Full alpha within u_half_width of the centre line, down to none half a
// pixel further: a box filter's coverage of a one-pixel line.
const char* const kWideLineFragment = R"(#version 330 core
in vec4 v_colour;
noperspective in float v_across;
uniform float u_half_width;
out vec4 o_colour;
void main() {
  float coverage = clamp(u_half_width + 0.5 - abs(v_across), 0.0, 1.0);
  o_colour = vec4(v_colour.rgb, v_colour.a * coverage);
}
)";

void push_wide_line(std::vector<float>& out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Rgb& c, double alpha_a, double alpha_b) {
  for (const auto& corner : kCorners) {
    const double alpha = corner[0] == 0 ? alpha_a : alpha_b;
    out.insert(out.end(),
               {static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z()),
                static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z()),
                static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                static_cast<float>(alpha), corner[0], corner[1]});
  }
}

std::vector<float> mesh_edge_vertices(const std::vector<MeshVertex>& triangles) {
  using P = std::array<float, 3>;
  struct Edge {
    P from, to, normal_a, normal_b;
  };
  std::vector<Edge> edges;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const float* n = triangles[t].normal;
    const P normal{n[0], n[1], n[2]};
    for (int k = 0; k < 3; ++k) {
      const float* u = triangles[t + k].position;
      const float* v = triangles[t + (k + 1) % 3].position;
      const P p{u[0], u[1], u[2]}, q{v[0], v[1], v[2]};
      bool seen = false;
      for (Edge& e : edges)
        if ((e.from == p && e.to == q) || (e.from == q && e.to == p)) {
          e.normal_b = normal;  // the edge's second face
          seen = true;
        }
      if (!seen) edges.push_back({p, q, normal, normal});
    }
  }
  std::vector<float> out;
  for (const Edge& e : edges)
    for (const auto& corner : kCorners)
      out.insert(out.end(), {e.from[0], e.from[1], e.from[2], e.to[0], e.to[1], e.to[2], corner[0],
                             corner[1], e.normal_a[0], e.normal_a[1], e.normal_a[2], e.normal_b[0],
                             e.normal_b[1], e.normal_b[2]});
  return out;
}

}  // namespace micro3d::render
