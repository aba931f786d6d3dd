#pragma once
// The 2D marks drawn over the 3D picture with cairo, placed with the same
// projection as the GL scene: hp bars of damaged units, death flashes and
// (optionally) each side's influence-map target. Trails and tracers are
// GL lines (scene_renderer.cpp): thousands of cairo strokes a frame cost
// more than the whole 3D scene.
#include <cairo.h>

#include "render/camera.hpp"
#include "render/scene.hpp"
#include "render/scene_renderer.hpp"
#include "render/style.hpp"

namespace micro3d::render {

void draw_overlay(cairo_t* cr, const Viewport& viewport, const SceneFrame& frame,
                  const Camera& camera, const RenderStyle& style);

}  // namespace micro3d::render
