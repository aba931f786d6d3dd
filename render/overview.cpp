#include "render/overview.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/compositor.hpp"

namespace micro3d::render {

cairo_surface_t* make_inset_ground(int width, int height, const Camera& overview,
                                   const WorldBox& world, const RenderStyle& style) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  const Eigen::Matrix4d m = view_projection(overview, double(width) / height);
  auto at = [&](const Eigen::Vector3d& p) {
    const Projected q = project(m, width, height, p);
    return Eigen::Vector2d(q.x, q.y);
  };
  // Opaque: the 3D scene's sky and ground pass skips what the inset covers
  // (SceneRenderer::draw), so nothing beneath may show through.
  cairo_set_source_rgba(cr, style.ground.r, style.ground.g, style.ground.b, 1.0);
  cairo_paint(cr);
  // The grid lines of the ground near what the overview sees (from the
  // side, the ground and the world's ceiling instead).
  const bool from_side = std::fabs((overview.eye - overview.target).normalized().z()) < 0.5;
  cairo_set_line_width(cr, 1);
  cairo_set_source_rgba(cr, style.grid.r, style.grid.g, style.grid.b, 0.25);
  if (from_side) {
    for (const double z : {0.0, world.max.z()}) {
      const Eigen::Vector3d left(world.min.x(), overview.target.y(), z);
      const Eigen::Vector3d right(world.max.x(), overview.target.y(), z);
      const Eigen::Vector3d front(overview.target.x(), world.min.y(), z);
      const Eigen::Vector3d back(overview.target.x(), world.max.y(), z);
      for (const auto& [a, b] : {std::pair{left, right}, std::pair{front, back}}) {
        const Eigen::Vector2d p = at(a), q = at(b);
        cairo_move_to(cr, p.x(), p.y());
        cairo_line_to(cr, q.x(), q.y());
      }
    }
  } else {
    const double step = style.grid_step;
    // What the overview sees, with room for its slant (it looks down at 85 degrees).
    const double reach = 1.3 * (overview.eye - overview.target).norm() *
                         std::tan(overview.fov_y_degrees * std::numbers::pi / 360) *
                         std::max(1.0, double(width) / height);
    for (int axis = 0; axis < 2; ++axis) {
      const double lo = std::max(world.min[axis], overview.target[axis] - reach);
      const double hi = std::min(world.max[axis], overview.target[axis] + reach);
      const int other = 1 - axis;
      const double from = std::max(world.min[other], overview.target[other] - reach);
      const double to = std::min(world.max[other], overview.target[other] + reach);
      for (double v = std::ceil(lo / step) * step; v <= hi; v += step) {
        Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
        a[axis] = b[axis] = v;
        a[other] = from, b[other] = to;
        const Eigen::Vector2d p = at(a), q = at(b);
        cairo_move_to(cr, p.x(), p.y());
        cairo_line_to(cr, q.x(), q.y());
      }
    }
  }
  cairo_stroke(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  return surface;
}

void draw_inset(cairo_t* cr, const Viewport& tile, const Viewport& inset, const Camera& overview,
                const Framing& framing, const SceneFrame& frame, const RenderStyle& style,
                cairo_surface_t* ground) {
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
  cairo_set_source_surface(cr, ground, inset.x, inset.y);
  cairo_paint(cr);
  // Trails, then each living unit as a dot in its side's colour.
  const auto& sides = style.hud.side_colours;
  cairo_set_line_width(cr, 1);
  for (const TrailDraw& t : frame.trails) {
    if (t.points.size() < 2) continue;
    // Every third point: the overview is too small to show more.
    for (std::size_t k = 0; k < t.points.size(); k += k + 3 < t.points.size() ? 3 : 1) {
      const Eigen::Vector2d p = at(t.points[k]);
      k == 0 ? cairo_move_to(cr, p.x(), p.y()) : cairo_line_to(cr, p.x(), p.y());
    }
    const Rgb& c = sides[t.side & 1];
    cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.55 * t.alpha);
    cairo_stroke(cr);
  }
  for (const UnitDraw& u : frame.units) {
    if (!u.alive) continue;
    const Eigen::Vector2d p = at(u.position);
    const Rgb& c = sides[u.side & 1];
    cairo_set_source_rgba(cr, c.r, c.g, c.b, u.alpha);
    cairo_arc(cr, p.x(), p.y(), u.side == 0 ? 2.5 : 1.8, 0, 2 * std::numbers::pi);
    cairo_fill(cr);
  }
  cairo_set_line_width(cr, 1.5);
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
