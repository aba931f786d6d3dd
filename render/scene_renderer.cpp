#include "render/scene_renderer.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "render/instance_frame_glsl.hpp"
#include "render/render_error.hpp"
#include "render/wide_lines.hpp"

namespace micro3d::render {
namespace {

constexpr int kPackInvertMesa = 0x8758;  // GL_MESA_pack_invert: read rows top-down

const std::string kMeshVertex = std::string("#version 330 core\n") + kInstanceFrameGlsl + R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 i_position;
layout(location = 3) in vec3 i_heading;
layout(location = 4) in vec4 i_colour;
layout(location = 5) in float i_size;
uniform mat4 u_view_projection;
uniform float u_shadow;  // 1: flattened onto the ground as a shadow
out vec3 v_normal;
out vec4 v_colour;
void main() {
  InstanceFrame f = instance_frame(i_heading);
  vec3 world = in_frame(f, i_position, a_position * i_size);
  if (u_shadow > 0.5) world.z = 0.5;
  v_normal = in_frame(f, vec3(0.0), a_normal);
  v_colour = i_colour;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 v_normal;
in vec4 v_colour;
uniform float u_shadow;
uniform vec4 u_shadow_colour;
out vec4 o_colour;
void main() {
  if (u_shadow > 0.5) {
    o_colour = vec4(u_shadow_colour.rgb, u_shadow_colour.a * v_colour.a);  // a ghost's is faint
    return;
  }
  vec3 n = normalize(v_normal);
  vec3 sun = normalize(vec3(0.35, 0.25, 0.9));
  float diffuse = max(dot(n, sun), 0.0);
  float sky = 0.5 + 0.5 * n.z;  // hemisphere light: lit from above, dimmer below
  vec3 lit = v_colour.rgb * (0.30 + 0.25 * sky + 0.65 * diffuse);
  o_colour = vec4(min(lit, vec3(1.0)), v_colour.a);
}
)";

// Sky, ground and grid in one full-screen pass (a triangle from gl_VertexID,
// no vertex buffer): each pixel's view ray meets the ground plane z = 0 or
// not. One unblended pass costs a software rasteriser far less than a sky,
// a translucent ground quad and a grid of lines drawn over each other.
const char* kSkyVertex = R"(#version 330 core
uniform mat4 u_inverse_view_projection;
out vec4 v_far;  // the far-plane point under the pixel, homogeneous (linear on screen)
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  v_far = u_inverse_view_projection * vec4(p, 1.0, 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* kSkyFragment = R"(#version 330 core
in vec4 v_far;
uniform vec3 u_eye;
uniform vec3 u_top;
uniform vec3 u_bottom;
uniform vec3 u_ground;
uniform vec3 u_grid;
uniform vec4 u_bounds;  // min x, min y, max x, max y
uniform float u_grid_step;
out vec4 o_colour;
void main() {
  vec3 dir = normalize(v_far.xyz / v_far.w - u_eye);
  vec3 sky = mix(u_bottom, u_top, smoothstep(-0.05, 0.6, dir.z));
  if (dir.z >= -1e-4 || u_eye.z <= 0.0) {
    o_colour = vec4(sky, 1.0);
    return;
  }
  float t = -u_eye.z / dir.z;
  vec2 hit = u_eye.xy + t * dir.xy;
  bool inside = all(greaterThanEqual(hit, u_bounds.xy)) && all(lessThanEqual(hit, u_bounds.zw));
  vec3 ground = inside ? u_ground : u_ground * 0.6;
  if (inside) {
    // Antialiased grid lines about one pixel wide, whatever the distance.
    vec2 cell = hit / u_grid_step;
    vec2 width = fwidth(cell);
    vec2 d = abs(fract(cell - 0.5) - 0.5) / max(width, vec2(1e-6));
    float line = 1.0 - min(min(d.x, d.y), 1.0);
    ground = mix(ground, u_grid, 0.25 * line);
  }
  // Far ground fades into the horizon's haze.
  float haze = smoothstep(0.0, 1.0, t / (t + 8.0 * u_eye.z + 1.0));
  o_colour = vec4(mix(ground, u_bottom, 0.6 * haze), 1.0);
}
)";

GlObject compile(const GlApi& gl, GLenum kind, const char* source) {
  GlObject shader = create_shader(gl, kind);
  gl.ShaderSource(shader.get(), 1, &source, nullptr);
  gl.CompileShader(shader.get());
  GLint ok = 0;
  gl.GetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl.GetShaderInfoLog(shader.get(), sizeof log, nullptr, log);
    for (char& c : log)
      if (c == '\n') c = ' ';
    throw RenderFailure(std::string("shader compilation failed: ") + log);
  }
  return shader;
}

GlObject link(const GlApi& gl, const char* vertex, const char* fragment) {
  GlObject program = create_program(gl);
  {
    // Deleted once linked: the program keeps what it needs.
    const GlObject vs = compile(gl, GL_VERTEX_SHADER, vertex);
    const GlObject fs = compile(gl, GL_FRAGMENT_SHADER, fragment);
    gl.AttachShader(program.get(), vs.get());
    gl.AttachShader(program.get(), fs.get());
    gl.LinkProgram(program.get());
  }
  GLint ok = 0;
  gl.GetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) throw RenderFailure("shader program failed to link");
  return program;
}

void set_matrix(const GlApi& gl, unsigned program, const char* name, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();  // column-major, as GL expects
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, name), 1, GL_FALSE, f.data());
}

// Attributes of kWideLineVertex: from, to, colour, corner.
void line_layout(const GlApi& gl) {
  const int sizes[] = {3, 3, 4, 2};
  int offset = 0;
  for (int a = 0; a < 4; ++a) {
    gl.EnableVertexAttribArray(a);
    gl.VertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, kWideLineFloats * sizeof(float),
                           reinterpret_cast<void*>(offset * sizeof(float)));
    offset += sizes[a];
  }
}

// The uniforms both wide-line programs share (wide_lines.hpp).
void set_line_uniforms(const GlApi& gl, unsigned program, const Eigen::Matrix4d& view_proj,
                       const Viewport& vp) {
  set_matrix(gl, program, "u_view_projection", view_proj);
  gl.Uniform2f(gl.GetUniformLocation(program, "u_half_viewport"), 0.5f * vp.width,
               0.5f * vp.height);
  gl.Uniform1f(gl.GetUniformLocation(program, "u_reach"), kLineReach);
  gl.Uniform1f(gl.GetUniformLocation(program, "u_half_width"), kLineHalfWidth);
}

// "0x0502": GL error codes are written in hex everywhere else.
std::string gl_error_text(GLenum e) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(e));
  return text;
}

constexpr int kInstanceFloats = 11;  // position 3, heading 3, colour 4, size 1
// The fringe's brightness: about the mean of a lit mesh's faces (kMeshFragment
// gives 0.3 to 1.2 times the side colour).
constexpr float kFringeShade = 0.8f;

}  // namespace

SceneRenderer::SceneRenderer(const GlApi& gl, int width, int height, const RenderStyle& style,
                             const WorldBox& world)
    : gl_(gl), width_(width), height_(height), style_(style), world_(world) {
  build_framebuffers();
  build_programs();
  build_meshes();
  build_lines();
}

void SceneRenderer::build_framebuffers() {
  msaa_fbo_ = gen_framebuffer(gl_);
  msaa_colour_ = gen_renderbuffer(gl_);
  msaa_depth_ = gen_renderbuffer(gl_);
  // One sample: a plain framebuffer, read back directly with no resolve pass.
  const int samples = style_.samples > 1 ? style_.samples : 0;
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour_.get());
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width_, height_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth_.get());
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width_,
                                     height_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              msaa_colour_.get());
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              msaa_depth_.get());
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderFailure("the multisampled framebuffer is incomplete (" + std::to_string(width_) +
                        "x" + std::to_string(height_) + ", " + std::to_string(style_.samples) +
                        " samples)");
  if (samples == 0) {
    pack_invert_ = probe_pack_invert();
    return;
  }
  resolve_fbo_ = gen_framebuffer(gl_);
  resolve_colour_ = gen_renderbuffer(gl_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, resolve_colour_.get());
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.get());
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_colour_.get());
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderFailure("the resolve framebuffer is incomplete");

  pack_invert_ = probe_pack_invert();
}

bool SceneRenderer::probe_pack_invert() {
  gl_.GetError();
  gl_.PixelStorei(kPackInvertMesa, 1);
  return gl_.GetError() == GL_NO_ERROR;
}

void SceneRenderer::build_programs() {
  mesh_program_ = link(gl_, kMeshVertex.c_str(), kMeshFragment);
  line_program_ = link(gl_, kWideLineVertex.c_str(), kWideLineFragment);
  edge_program_ = link(gl_, kMeshEdgeVertex.c_str(), kWideLineFragment);
  sky_program_ = link(gl_, kSkyVertex, kSkyFragment);
  sky_vao_ = gen_vertex_array(gl_);
}

// One vertex array per mesh: its vertices, and the per-instance attributes
// (position, heading, colour, size) from the shared instance buffer.
void SceneRenderer::build_meshes() {
  instance_vbo_ = gen_buffer(gl_);
  meshes_.resize(kUnitMeshNames.size());
  for (const auto& entry : kUnitMeshNames) {
    const std::vector<MeshVertex> vertices = unit_mesh(entry.value);
    Mesh& m = meshes_[static_cast<std::size_t>(entry.value)];
    m.vertices = static_cast<int>(vertices.size());
    m.vao = gen_vertex_array(gl_);
    m.vbo = gen_buffer(gl_);
    gl_.BindVertexArray(m.vao.get());
    gl_.BindBuffer(GL_ARRAY_BUFFER, m.vbo.get());
    gl_.BufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(MeshVertex), vertices.data(),
                   GL_STATIC_DRAW);
    gl_.EnableVertexAttribArray(0);
    gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), nullptr);
    gl_.EnableVertexAttribArray(1);
    gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                            reinterpret_cast<void*>(3 * sizeof(float)));
    gl_.BindBuffer(GL_ARRAY_BUFFER, instance_vbo_.get());
    const int stride = kInstanceFloats * sizeof(float);
    const int sizes[] = {3, 3, 4, 1};
    int offset = 0;
    for (int a = 0; a < 4; ++a) {
      gl_.EnableVertexAttribArray(2 + a);
      gl_.VertexAttribPointer(2 + a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(offset * sizeof(float)));
      gl_.VertexAttribDivisor(2 + a, 1);
      offset += sizes[a];
    }
    // Its edges for the silhouette's fringe: from, to, corner; then the
    // same per-instance attributes one location on.
    const std::vector<float> edges = mesh_edge_vertices(vertices);
    m.edge_vertices = static_cast<int>(edges.size() / kMeshEdgeFloats);
    m.edge_vao = gen_vertex_array(gl_);
    m.edge_vbo = gen_buffer(gl_);
    gl_.BindVertexArray(m.edge_vao.get());
    gl_.BindBuffer(GL_ARRAY_BUFFER, m.edge_vbo.get());
    gl_.BufferData(GL_ARRAY_BUFFER, edges.size() * sizeof(float), edges.data(), GL_STATIC_DRAW);
    // Locations 0 to 2 and then 7, 8 (the faces' normals): 3 to 6 are the
    // instance's.
    const int edge_sizes[] = {3, 3, 2, 3, 3};
    const int edge_locations[] = {0, 1, 2, 7, 8};
    offset = 0;
    for (int a = 0; a < 5; ++a) {
      gl_.EnableVertexAttribArray(edge_locations[a]);
      gl_.VertexAttribPointer(edge_locations[a], edge_sizes[a], GL_FLOAT, GL_FALSE,
                              kMeshEdgeFloats * sizeof(float),
                              reinterpret_cast<void*>(offset * sizeof(float)));
      offset += edge_sizes[a];
    }
    gl_.BindBuffer(GL_ARRAY_BUFFER, instance_vbo_.get());
    offset = 0;
    for (int a = 0; a < 4; ++a) {
      gl_.EnableVertexAttribArray(3 + a);
      gl_.VertexAttribPointer(3 + a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(offset * sizeof(float)));
      gl_.VertexAttribDivisor(3 + a, 1);
      offset += sizes[a];
    }
  }
  instances_by_mesh_.resize(meshes_.size());
}

// The world's bounds as a wire box (the ground grid is drawn per pixel), and
// the buffer each frame's lines are streamed into.
void SceneRenderer::build_lines() {
  std::vector<float> lines;
  const Eigen::Vector3d lo = world_.min, hi = world_.max;
  const Eigen::Vector3d c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()},
                                {hi.x(), hi.y(), lo.z()}, {lo.x(), hi.y(), lo.z()},
                                {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                                {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                            {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto& e : edges) push_wide_line(lines, c[e[0]], c[e[1]], style_.grid, 0.6, 0.6);
  static_line_vertices_ = static_cast<int>(lines.size() / kWideLineFloats);
  static_lines_vao_ = gen_vertex_array(gl_);
  static_lines_vbo_ = gen_buffer(gl_);
  gl_.BindVertexArray(static_lines_vao_.get());
  gl_.BindBuffer(GL_ARRAY_BUFFER, static_lines_vbo_.get());
  gl_.BufferData(GL_ARRAY_BUFFER, lines.size() * sizeof(float), lines.data(), GL_STATIC_DRAW);
  line_layout(gl_);

  dynamic_lines_vao_ = gen_vertex_array(gl_);
  dynamic_lines_vbo_ = gen_buffer(gl_);
  gl_.BindVertexArray(dynamic_lines_vao_.get());
  gl_.BindBuffer(GL_ARRAY_BUFFER, dynamic_lines_vbo_.get());
  line_layout(gl_);
  gl_.BindVertexArray(0);
}

void SceneRenderer::clear(bool colour) {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Viewport(0, 0, width_, height_);
  gl_.ClearColor(0, 0, 0, 1);
  gl_.Clear(colour ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_DEPTH_BUFFER_BIT);
}

void SceneRenderer::upload_instances(const SceneFrame& frame, const Camera& camera,
                                     int viewport_height, double min_unit_pixels) {
  for (auto& v : instances_by_mesh_) v.clear();
  for (const UnitDraw& u : frame.units) {
    if (!u.alive) continue;
    const Rgb& c = style_.hud.side_colours[u.side & 1];
    auto& out = instances_by_mesh_[static_cast<std::size_t>(u.mesh)];
    out.insert(
        out.end(),
        {static_cast<float>(u.position.x()), static_cast<float>(u.position.y()),
         static_cast<float>(u.position.z()), static_cast<float>(u.heading.x()),
         static_cast<float>(u.heading.y()), static_cast<float>(u.heading.z()),
         static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
         static_cast<float>(u.alpha),
         static_cast<float>(drawn_unit_size(camera, viewport_height, u.size, min_unit_pixels))});
  }
}

// GL's origin is bottom-left; viewports are given top-left.
void SceneRenderer::scissor(const Viewport& r) {
  gl_.Scissor(r.x, height_ - r.y - r.height, r.width, r.height);
}

void SceneRenderer::draw(const SceneFrame& frame, const Camera& camera, const Viewport& vp,
                         double min_unit_pixels, const Viewport* opaque) {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
  gl_.Viewport(vp.x, height_ - vp.y - vp.height, vp.width, vp.height);
  gl_.Enable(GL_SCISSOR_TEST);
  const Eigen::Matrix4d view_proj = view_projection(camera, double(vp.width) / vp.height);

  draw_ground_and_sky(camera, view_proj, vp, opaque);
  scissor(vp);
  gl_.Enable(GL_BLEND);
  // Colour blends; the destination keeps the cleared alpha of 1 (opaque frames).
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  draw_lines(frame, vp, view_proj);
  draw_units(frame, camera, vp, view_proj, min_unit_pixels);
  gl_.DepthMask(GL_TRUE);
  gl_.BindVertexArray(0);
}

// The one full-viewport pass (kSkyFragment), unblended and without depth,
// over the viewport less the `opaque` rectangle (up to four bands round it).
// What else is drawn under that rectangle (lines, units) the 2D layer covers
// whatever the pixels beneath.
void SceneRenderer::draw_ground_and_sky(const Camera& camera, const Eigen::Matrix4d& view_proj,
                                        const Viewport& vp, const Viewport* opaque) {
  const unsigned program = sky_program_.get();
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  gl_.UseProgram(program);
  auto colour = [&](const char* name, const Rgb& c) {
    gl_.Uniform3f(gl_.GetUniformLocation(program, name), c.r, c.g, c.b);
  };
  colour("u_top", style_.sky_top);
  colour("u_bottom", style_.sky_bottom);
  colour("u_ground", style_.ground);
  colour("u_grid", style_.grid);
  set_matrix(gl_, program, "u_inverse_view_projection", view_proj.inverse());
  gl_.Uniform3f(gl_.GetUniformLocation(program, "u_eye"), camera.eye.x(), camera.eye.y(),
                camera.eye.z());
  gl_.Uniform4f(gl_.GetUniformLocation(program, "u_bounds"), world_.min.x(), world_.min.y(),
                world_.max.x(), world_.max.y());
  gl_.Uniform1f(gl_.GetUniformLocation(program, "u_grid_step"), style_.grid_step);
  gl_.BindVertexArray(sky_vao_.get());
  const int x0 = vp.x, y0 = vp.y, x1 = vp.x + vp.width, y1 = vp.y + vp.height;
  const int cx0 = opaque ? std::clamp(opaque->x, x0, x1) : x0;
  const int cx1 = opaque ? std::clamp(opaque->x + opaque->width, x0, x1) : x0;
  const int cy0 = opaque ? std::clamp(opaque->y, y0, y1) : y0;
  const int cy1 = opaque ? std::clamp(opaque->y + opaque->height, y0, y1) : y0;
  if (cx0 >= cx1 || cy0 >= cy1) {  // nothing of the viewport covered
    scissor(vp);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    return;
  }
  const Viewport bands[4] = {{x0, y0, x1 - x0, cy0 - y0},
                             {x0, cy1, x1 - x0, y1 - cy1},
                             {x0, cy0, cx0 - x0, cy1 - cy0},
                             {cx1, cy0, x1 - cx1, cy1 - cy0}};
  for (const Viewport& b : bands) {
    if (b.width <= 0 || b.height <= 0) continue;
    scissor(b);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  }
}

// The world's bounds, then drop lines from each unit to the ground, fading
// trails and shot tracers: all of a frame's lines in one draw call. Lines
// write no depth.
void SceneRenderer::draw_lines(const SceneFrame& frame, const Viewport& vp,
                               const Eigen::Matrix4d& view_proj) {
  gl_.UseProgram(line_program_.get());
  set_line_uniforms(gl_, line_program_.get(), view_proj, vp);
  gl_.DepthMask(GL_FALSE);
  gl_.BindVertexArray(static_lines_vao_.get());
  gl_.DrawArrays(GL_TRIANGLES, 0, static_line_vertices_);

  const auto& sides = style_.hud.side_colours;
  dynamic_lines_.clear();
  for (const UnitDraw& u : frame.units) {
    if (!u.alive) continue;
    push_wide_line(dynamic_lines_, u.position, {u.position.x(), u.position.y(), 0},
                   sides[u.side & 1], 0.45 * u.alpha, 0.1 * u.alpha);
  }
  for (const TrailDraw& t : frame.trails) {
    const std::size_t n = t.points.size();
    for (std::size_t k = 1; k < n; ++k)
      push_wide_line(dynamic_lines_, t.points[k - 1], t.points[k], sides[t.side & 1],
                     0.7 * t.alpha * double(k - 1) / (n - 1), 0.7 * t.alpha * double(k) / (n - 1));
  }
  const Rgb hot{1.0, 1.0, 0.8};
  for (const TracerDraw& tr : frame.tracers) {
    const double fade = 1 - tr.age;
    push_wide_line(dynamic_lines_, tr.from, tr.to, hot, 0.95 * fade, 0.95 * fade);
  }
  if (dynamic_lines_.empty()) return;
  gl_.BindVertexArray(dynamic_lines_vao_.get());
  gl_.BindBuffer(GL_ARRAY_BUFFER, dynamic_lines_vbo_.get());
  gl_.BufferData(GL_ARRAY_BUFFER, dynamic_lines_.size() * sizeof(float), dynamic_lines_.data(),
                 GL_STREAM_DRAW);
  gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<int>(dynamic_lines_.size() / kWideLineFloats));
}

// Shadows flattened onto the ground (no depth written), then the lit units,
// instanced per mesh.
void SceneRenderer::draw_units(const SceneFrame& frame, const Camera& camera, const Viewport& vp,
                               const Eigen::Matrix4d& view_proj, double min_unit_pixels) {
  upload_instances(frame, camera, vp.height, min_unit_pixels);
  const unsigned program = mesh_program_.get();
  gl_.UseProgram(program);
  set_matrix(gl_, program, "u_view_projection", view_proj);
  // One layer of a closed mesh's flattened faces (the back faces are
  // culled; each point of a unit's shadow was under two layers of 0.45
  // before, 1 - 0.55^2 = 0.6975 in all, the same colour).
  gl_.Uniform4f(gl_.GetUniformLocation(program, "u_shadow_colour"), 0.02f, 0.03f, 0.03f, 0.6975f);
  // Passes: 0 shadows, 1 the silhouettes' fringe (only without multisampling,
  // which blends the edges itself), 2 the lit meshes over it. The shadows
  // and the meshes draw only the faces turned to the camera (wound
  // counter-clockwise from outside, render/meshes.cpp): a back face is
  // hidden by the front, or would darken a shadow twice.
  gl_.CullFace(GL_BACK);
  for (int pass = 0; pass < 3; ++pass) {
    if (pass == 1 && style_.samples > 1) continue;
    const unsigned p = pass == 1 ? edge_program_.get() : program;
    gl_.UseProgram(p);
    if (pass == 1) {
      gl_.Disable(GL_CULL_FACE);  // a quad's winding follows its edge's direction on screen
      set_line_uniforms(gl_, p, view_proj, vp);
      gl_.Uniform1f(gl_.GetUniformLocation(p, "u_shade"), kFringeShade);
      gl_.Uniform3f(gl_.GetUniformLocation(p, "u_eye"), camera.eye.x(), camera.eye.y(),
                    camera.eye.z());
    } else {
      gl_.Enable(GL_CULL_FACE);
      gl_.Uniform1f(gl_.GetUniformLocation(p, "u_shadow"), pass == 0 ? 1.0f : 0.0f);
    }
    gl_.DepthMask(pass == 2 ? GL_TRUE : GL_FALSE);
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
      const auto& inst = instances_by_mesh_[m];
      if (inst.empty()) continue;
      const Mesh& mesh = meshes_[m];
      gl_.BindVertexArray(pass == 1 ? mesh.edge_vao.get() : mesh.vao.get());
      gl_.BindBuffer(GL_ARRAY_BUFFER, instance_vbo_.get());
      gl_.BufferData(GL_ARRAY_BUFFER, inst.size() * sizeof(float), inst.data(), GL_STREAM_DRAW);
      gl_.DrawArraysInstanced(GL_TRIANGLES, 0, pass == 1 ? mesh.edge_vertices : mesh.vertices,
                              static_cast<int>(inst.size() / kInstanceFloats));
    }
  }
  gl_.Disable(GL_CULL_FACE);
}

void SceneRenderer::read(Image& out) {
  if (out.width != width_ || out.height != height_ || out.stride != 4 * width_)
    out = Image(width_, height_);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_.get());
  if (resolve_fbo_.get() != 0) {  // multisampled: resolved into the one-sample buffer first
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.get());
  }
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_BGRA, GL_UNSIGNED_BYTE, out.pixels.data());
  if (!pack_invert_) {
    // Bottom-up rows from GL: swap them into top-down order.
    std::vector<std::uint8_t> row(out.stride);
    for (int y = 0; y < height_ / 2; ++y) {
      std::memcpy(row.data(), out.row(y), out.stride);
      std::memcpy(out.row(y), out.row(height_ - 1 - y), out.stride);
      std::memcpy(out.row(height_ - 1 - y), row.data(), out.stride);
    }
  }
  if (const GLenum e = gl_.GetError(); e != GL_NO_ERROR)
    throw RenderFailure("OpenGL error " + gl_error_text(e) + " while rendering");
}

}  // namespace micro3d::render
