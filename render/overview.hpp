#pragma once
// The overview inset's 2D marks (cairo, over the inset's own GL picture of
// the whole skirmish): its border, and each main view drawn on it as the
// rectangle it sees at its target's distance, with the eye it looks from.
#include <cairo.h>

#include "render/camera.hpp"
#include "render/camera_path.hpp"
#include "render/scene_renderer.hpp"

namespace micro3d::render {

// `tile` is the main picture the framing's views share; `inset` the
// overview's place in it, seen by `overview`.
void draw_inset_frame(cairo_t* cr, const Viewport& tile, const Viewport& inset,
                      const Camera& overview, const Framing& framing);

}  // namespace micro3d::render
