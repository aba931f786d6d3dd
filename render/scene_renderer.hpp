#pragma once
// Draws a SceneFrame with OpenGL 3.3 core into a framebuffer object and reads
// it back as a top-down BGRA image. By default (style samples 1) the buffer
// has one sample and the edges are antialiased by the shaders: the ground
// grid analytically (the sky pass), lines and the units' silhouettes as
// screen-space quads that fade over their last pixel (wide_lines.hpp). With
// samples > 1 the buffer is multisampled and resolved before the read, which
// on llvmpipe about doubles the cost of a frame (docs/PERFORMANCE.md). The scene: a sky gradient,
// the ground grid at altitude 0 and the world's bounds, each unit as a lit oriented mesh with a
// ground shadow and a drop line so altitude reads in 3D. Trails, tracers, hp bars and flashes are
// the 2D overlay's (overlay.hpp).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/camera.hpp"
#include "render/gl_api.hpp"
#include "render/gl_objects.hpp"
#include "render/image.hpp"
#include "render/meshes.hpp"
#include "render/scene.hpp"
#include "render/style.hpp"

namespace micro3d::render {

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // top-left origin, in image pixels
};

class SceneRenderer {
 public:
  // Each unit is drawn with the mesh and size its UnitDraw carries, so tiles
  // of replays with different unit types share one renderer.
  SceneRenderer(const GlApi& gl, int width, int height, const RenderStyle& style,
                const WorldBox& world);
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Clears depth, and colour when asked (the ground pass covers every pixel
  // of a viewport, so only the gaps between tiles need it).
  void clear(bool colour);
  // Units are drawn at least `min_unit_pixels` long (drawn_unit_size).
  // `opaque`, when given, is a rectangle an opaque 2D layer will cover (the
  // overview inset): the sky and ground pass, three fifths of a frame's
  // cost on llvmpipe, skips it.
  void draw(const SceneFrame& frame, const Camera& camera, const Viewport& viewport,
            double min_unit_pixels, const Viewport* opaque = nullptr);
  // Resolves the samples (if multisampled) and reads the whole image back.
  void read(Image& out);

 private:
  struct Mesh {
    GlObject vao, vbo;
    int vertices = 0;
    GlObject edge_vao, edge_vbo;  // its edges as wide-line quads (wide_lines.hpp)
    int edge_vertices = 0;
  };

  void build_framebuffers();
  void build_programs();
  void build_meshes();
  void build_lines();
  void draw_ground_and_sky(const Camera& camera, const Eigen::Matrix4d& view_proj,
                           const Viewport& viewport, const Viewport* opaque);
  void scissor(const Viewport& r);
  void draw_lines(const SceneFrame& frame, const Viewport& viewport,
                  const Eigen::Matrix4d& view_proj);
  bool probe_pack_invert();
  void draw_units(const SceneFrame& frame, const Camera& camera, const Viewport& viewport,
                  const Eigen::Matrix4d& view_proj, double min_unit_pixels);
  void upload_instances(const SceneFrame& frame, const Camera& camera, int viewport_height,
                        double min_unit_pixels);

  const GlApi& gl_;
  int width_, height_;
  RenderStyle style_;
  WorldBox world_;

  // Every GL object is owned by a handle, declared in the order they are
  // made: a constructor that throws half way deletes what it made.
  GlObject msaa_fbo_, msaa_colour_, msaa_depth_;
  GlObject resolve_fbo_, resolve_colour_;
  bool pack_invert_ = false;

  GlObject mesh_program_, line_program_, edge_program_, sky_program_;
  GlObject sky_vao_;
  GlObject instance_vbo_;
  std::vector<Mesh> meshes_;  // indexed by UnitMesh
  GlObject static_lines_vao_, static_lines_vbo_;
  int static_line_vertices_ = 0;
  GlObject dynamic_lines_vao_, dynamic_lines_vbo_;

  // Scratch refilled every frame (no allocation once warm).
  std::vector<std::vector<float>> instances_by_mesh_;
  std::vector<float> dynamic_lines_;
};

}  // namespace micro3d::render
