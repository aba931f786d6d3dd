#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace micro3d::render {
namespace {

void set_colour(cairo_t* cr, const Rgb& c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// Each living player unit's weapon reach, a faint ring on the level of the
// unit (a circle in 3D, so it foreshortens like the ground), and its cooldown,
// an arc round the unit that fills clockwise from the top as the weapon
// recharges (a whole circle: ready to fire).
template <typename At>
void draw_rings(cairo_t* cr, const SceneFrame& frame, At at, double scale,
                const RenderStyle& style) {
  constexpr int kSegments = 64;
  const Rgb& colour = style.hud.side_colours[0];
  for (const UnitDraw& u : frame.units) {
    if (!u.alive || u.side != 0 || u.reach <= 0) continue;
    const Projected centre = at(u.position);
    if (centre.depth <= 0) continue;
    bool drawn = false;
    for (int k = 0; k <= kSegments; ++k) {
      const double a = 2 * std::numbers::pi * k / kSegments;
      const Projected q = at(u.position + u.reach * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
      if (q.depth <= 0) {
        drawn = false;
        continue;
      }
      drawn ? cairo_line_to(cr, q.x, q.y) : cairo_move_to(cr, q.x, q.y);
      drawn = true;
    }
    set_colour(cr, colour, style.ring_alpha * u.alpha);
    cairo_set_line_width(cr, 1.5 * scale);
    cairo_stroke(cr);
    const double r = 16 * scale, ready = 1 - u.cooldown;
    cairo_new_sub_path(cr);
    cairo_arc(cr, centre.x, centre.y, r, 0, 2 * std::numbers::pi);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.35 * u.alpha);
    cairo_set_line_width(cr, 3 * scale);
    cairo_stroke(cr);
    if (ready > 0) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, centre.x, centre.y, r, -std::numbers::pi / 2,
                -std::numbers::pi / 2 + 2 * std::numbers::pi * ready);
      cairo_set_source_rgba(cr, 1, 1, 1, 0.85 * u.alpha);
      cairo_stroke(cr);
    }
  }
}

}  // namespace

void draw_overlay(cairo_t* cr, const Viewport& vp, const SceneFrame& frame, const Camera& camera,
                  const RenderStyle& style) {
  cairo_save(cr);
  cairo_rectangle(cr, vp.x, vp.y, vp.width, vp.height);
  cairo_clip(cr);
  cairo_translate(cr, vp.x, vp.y);
  const Eigen::Matrix4d m = view_projection(camera, double(vp.width) / vp.height);
  const double scale = std::min(vp.width, vp.height) / 720.0;  // marks sized for 720p
  auto at = [&](const Eigen::Vector3d& p) { return project(m, vp.width, vp.height, p); };

  if (style.rings) draw_rings(cr, frame, at, scale, style);

  for (const UnitDraw& u : frame.units) {
    const Projected p = at(u.position);
    if (p.depth <= 0) continue;
    if (u.alive && u.hp_fraction < 1) {
      // hp bar above a damaged unit (full ones would only clutter a clump).
      const double w = 26 * scale, h = 4 * scale, y = p.y - 22 * scale;
      cairo_set_source_rgba(cr, 0, 0, 0, 0.55 * u.alpha);
      cairo_rectangle(cr, p.x - w / 2 - 1, y - 1, w + 2, h + 2);
      cairo_fill(cr);
      const double f = u.hp_fraction;
      cairo_set_source_rgba(cr, std::min(1.0, 2 * (1 - f)), std::min(1.0, 2 * f), 0.2,
                            0.95 * u.alpha);
      cairo_rectangle(cr, p.x - w / 2, y, w * f, h);
      cairo_fill(cr);
    } else if (u.since_death >= 0 && u.since_death < style.death_flash_seconds) {
      // Death flash: an expanding, fading burst.
      const double s = u.since_death / style.death_flash_seconds;
      const double r = (10 + 40 * s) * scale;
      cairo_pattern_t* g = cairo_pattern_create_radial(p.x, p.y, 0, p.x, p.y, r);
      cairo_pattern_add_color_stop_rgba(g, 0, 1, 1, 0.9, 0.95 * (1 - s));
      cairo_pattern_add_color_stop_rgba(g, 0.35, 1, 0.7, 0.2, 0.75 * (1 - s));
      cairo_pattern_add_color_stop_rgba(g, 1, 1, 0.3, 0.1, 0);
      cairo_set_source(cr, g);
      cairo_arc(cr, p.x, p.y, r, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
      cairo_pattern_destroy(g);
    }
  }

  for (int side = 0; side < 2; ++side) {
    if (!frame.im_targets[side]) continue;
    const Projected p = at(*frame.im_targets[side]);
    if (p.depth <= 0) continue;
    const double r = 12 * scale;
    set_colour(cr, style.hud.side_colours[side], 0.9);
    cairo_set_line_width(cr, 1.5 * scale);
    cairo_arc(cr, p.x, p.y, r, 0, 2 * std::numbers::pi);
    cairo_stroke(cr);
    for (int k = 0; k < 4; ++k) {
      const double a = k * std::numbers::pi / 2;
      cairo_move_to(cr, p.x + std::cos(a) * r * 0.5, p.y + std::sin(a) * r * 0.5);
      cairo_line_to(cr, p.x + std::cos(a) * r * 1.5, p.y + std::sin(a) * r * 1.5);
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

}  // namespace micro3d::render
