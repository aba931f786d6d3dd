#pragma once
// Draws a SceneFrame with OpenGL 3.3 core into a 4x multisampled framebuffer
// object (the off-screen default framebuffer has no samples), resolves it and
// reads it back as a top-down BGRA image. The scene: a sky gradient, the
// ground grid at altitude 0 and the world's bounds, each unit as a lit
// oriented mesh with a ground shadow and a drop line so altitude reads in 3D.
// Trails, tracers, hp bars and flashes are the 2D overlay's (overlay.hpp).
#include <vector>

#include "render/camera.hpp"
#include "render/gl_api.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/style.hpp"

namespace micro3d::render {

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // top-left origin, in image pixels
};

class SceneRenderer {
 public:
  // `type_names`: the replay's unit types, matched to style.types by name.
  SceneRenderer(const GlApi& gl, int width, int height, const RenderStyle& style,
                const WorldBox& world, const std::vector<std::string>& type_names);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Clears depth, and colour when asked (the ground pass covers every pixel
  // of a viewport, so only the gaps between tiles need it).
  void clear(bool colour);
  void draw(const SceneFrame& frame, const Camera& camera, const Viewport& viewport);
  // Resolves the samples and reads the whole image back.
  void read(Image& out);

 private:
  void build_programs();
  void build_static_geometry();
  void upload_instances(const SceneFrame& frame, double min_size);

  const GlApi& gl_;
  int width_, height_;
  RenderStyle style_;
  WorldBox world_;
  std::vector<int> type_mesh_;  // mesh index per unit type
  std::vector<double> type_size_;

  unsigned msaa_fbo_ = 0, msaa_colour_ = 0, msaa_depth_ = 0;
  unsigned resolve_fbo_ = 0, resolve_colour_ = 0;
  bool pack_invert_ = false;

  unsigned mesh_program_ = 0, line_program_ = 0, sky_program_ = 0;
  unsigned sky_vao_ = 0;
  struct Mesh {
    unsigned vao = 0, vbo = 0;
    int vertices = 0;
  };
  std::vector<Mesh> meshes_;  // dart, diamond
  unsigned instance_vbo_ = 0;
  unsigned static_lines_vao_ = 0, static_lines_vbo_ = 0;
  int static_line_vertices_ = 0;
  unsigned dynamic_lines_vao_ = 0, dynamic_lines_vbo_ = 0;

  // Scratch refilled every frame (no allocation once warm).
  std::vector<float> instances_;
  std::vector<std::vector<float>> instances_by_mesh_;
  std::vector<float> dynamic_lines_;
};

}  // namespace micro3d::render
