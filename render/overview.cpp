#include "render/overview.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/compositor.hpp"

namespace micro3d::render {

void draw_inset_frame(cairo_t* cr, const Viewport& tile, const Viewport& inset,
                      const Camera& overview, const Framing& framing) {
  cairo_save(cr);
  cairo_set_line_width(cr, 1.5);
  cairo_set_source_rgba(cr, 0.9, 0.92, 0.95, 0.85);
  cairo_rectangle(cr, inset.x - 0.75, inset.y - 0.75, inset.width + 1.5, inset.height + 1.5);
  cairo_stroke(cr);
  cairo_rectangle(cr, inset.x, inset.y, inset.width, inset.height);
  cairo_clip(cr);
  const Eigen::Matrix4d m = view_projection(overview, double(inset.width) / inset.height);
  auto at = [&](const Eigen::Vector3d& p) {
    const Projected q = project(m, inset.width, inset.height, p);
    return Eigen::Vector2d(inset.x + q.x, inset.y + q.y);
  };
  for (int v = 0; v < framing.view_count; ++v) {
    const Camera& c = framing.views[v].camera;
    const Viewport vp = view_viewport(tile, framing.views[v]);
    // The view's rectangle at its target's distance, in the camera's axes.
    const Eigen::Vector3d forward = (c.target - c.eye).normalized();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    if (std::fabs(forward.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d right = forward.cross(up).normalized();
    const Eigen::Vector3d true_up = right.cross(forward);
    const double half_h =
        (c.target - c.eye).norm() * std::tan(c.fov_y_degrees * std::numbers::pi / 360);
    const double half_w = half_h * vp.width / std::max(1, vp.height);
    const Eigen::Vector3d corners[4] = {
        c.target - right * half_w - true_up * half_h, c.target + right * half_w - true_up * half_h,
        c.target + right * half_w + true_up * half_h, c.target - right * half_w + true_up * half_h};
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d p = at(corners[k]);
      k == 0 ? cairo_move_to(cr, p.x(), p.y()) : cairo_line_to(cr, p.x(), p.y());
    }
    cairo_close_path(cr);
    cairo_stroke(cr);
    // Where it looks from: the eye as a dot and its line of sight.
    const Eigen::Vector2d e = at(c.eye), t = at(c.target);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.55);
    cairo_move_to(cr, e.x(), e.y());
    cairo_line_to(cr, t.x(), t.y());
    cairo_stroke(cr);
    cairo_arc(cr, e.x(), e.y(), 2.5, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

}  // namespace micro3d::render
