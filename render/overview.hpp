#pragma once
// The overview inset, drawn with cairo over the frame (a map, not a second
// GL picture: on llvmpipe a second scene pass cost as much as a sixth of a
// frame for a corner): the ground and its grid, every unit's trail and
// place in its side's colour as the overview camera sees them, and each of
// the main camera's views as the rectangle it sees at its target's distance
// with the eye it looks from.
#include <cairo.h>

#include "render/camera.hpp"
#include "render/camera_path.hpp"
#include "render/scene.hpp"
#include "render/scene_renderer.hpp"
#include "render/style.hpp"

namespace micro3d::render {

// The inset's ground and grid, which never change in a clip (its camera is
// fixed): drawn once into a surface of the inset's size (the caller
// destroys it) and painted under every frame's marks.
cairo_surface_t* make_inset_ground(int width, int height, const Camera& overview,
                                   const WorldBox& world, const RenderStyle& style);

// `tile` is the main picture the framing's views share; `inset` the
// overview's place in it, seen by `overview` (render/director.hpp,
// overview_camera), over `ground` (make_inset_ground of its size).
void draw_inset(cairo_t* cr, const Viewport& tile, const Viewport& inset, const Camera& overview,
                const Framing& framing, const SceneFrame& frame, const RenderStyle& style,
                cairo_surface_t* ground);

}  // namespace micro3d::render
