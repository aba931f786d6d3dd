// The sky and ground pass skips the rectangle an opaque 2D layer will cover
// (SceneRenderer::draw's `opaque`, the overview inset): inside it the
// framebuffer keeps what it had, outside it every pixel is what the whole
// pass draws, whichever corner or edge of the viewport the rectangle is on;
// and the inset's ground, which lets the compositor skip it, is opaque.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstring>
#include <memory>

#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/overview.hpp"
#include "render/scene.hpp"
#include "render/scene_renderer.hpp"
#include "render/style.hpp"

namespace micro3d::render {
namespace {

const std::string kStyle = MICRO3D_TEST_CONFIG_DIR "/render.yaml";
constexpr int kW = 320, kH = 180;

Image draw(const Viewport& view, const Viewport* opaque) {
  static std::unique_ptr<GlContext> gl = create_gl_context("auto");
  const RenderStyle style = load_style(kStyle);
  WorldBox world;
  world.min = {0, 0, 0}, world.max = {2000, 2000, 500};
  SceneRenderer scene(gl->gl(), kW, kH, style, world);
  scene.clear(true);  // black, alpha 1
  Camera camera;
  // Straight down on the middle of the world: ground and grid, and no line
  // of the world's bounds, in view.
  camera.eye = {1000, 999.9, 1000};
  camera.target = {1000, 1000, 0};
  scene.draw({}, camera, view, style.min_unit_pixels, opaque);
  Image out;
  scene.read(out);
  return out;
}

bool inside(const Viewport& r, int x, int y) {
  return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
}

TEST(SceneOpaque, TheSkyPassLeavesTheCoveredRectangleAndDrawsEverythingElse) {
  const Viewport view{20, 10, 280, 160};
  const Image whole = draw(view, nullptr);
  const Viewport rects[] = {{200, 14, 90, 50},   // the inset's corner, inside the viewport
                            {250, 0, 100, 60},   // past the viewport's top-right corner
                            {60, 60, 80, 40},    // in the middle: four bands round it
                            {0, 0, kW, kH},      // all of it
                            {400, 10, 20, 20}};  // outside: nothing covered
  for (const Viewport& r : rects) {
    const Image part = draw(view, &r);
    int kept = 0, drawn = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const unsigned char* p = part.row(y) + 4 * x;
        const unsigned char* w = whole.row(y) + 4 * x;
        if (inside(view, x, y) && inside(r, x, y)) {
          // Nothing drawn there: the cleared black.
          EXPECT_EQ(p[0] | p[1] | p[2], 0) << x << ", " << y;
          ++kept;
        } else {
          EXPECT_EQ(std::memcmp(p, w, 4), 0) << x << ", " << y;
          drawn += inside(view, x, y);
        }
      }
    if (r.width == kW) {
      EXPECT_EQ(drawn, 0);
    }
    if (r.x == 400) {
      EXPECT_EQ(kept, 0);
    }
    if (r.x == 60) {
      EXPECT_EQ(kept, 80 * 40);
    }
  }
  // The whole pass does draw: the ground, not black.
  const unsigned char* centre = whole.row(kH / 2) + 4 * (kW / 2);
  EXPECT_GT(centre[0] + centre[1] + centre[2], 0);
}

// What lets the pass skip the inset: its ground is opaque in every pixel,
// so neither the scene beneath nor anything an earlier frame left in the
// framebuffer there (lines and units are still drawn under it) shows.
TEST(SceneOpaque, TheInsetsGroundIsOpaqueEverywhere) {
  const RenderStyle style = load_style(kStyle);
  WorldBox world;
  world.min = {-16000, -16000, 0}, world.max = {26000, 26000, 1000};
  for (const bool from_side : {false, true}) {
    Camera overview;
    overview.target = {5000, 5000, 500};
    overview.eye =
        from_side ? Eigen::Vector3d(5000, -30000, 600) : Eigen::Vector3d(5000, 4000, 40000);
    cairo_surface_t* ground = make_inset_ground(96, 54, overview, world, style);
    ASSERT_EQ(cairo_surface_status(ground), CAIRO_STATUS_SUCCESS);
    const unsigned char* data = cairo_image_surface_get_data(ground);
    const int stride = cairo_image_surface_get_stride(ground);
    int translucent = 0;
    for (int y = 0; y < 54; ++y)
      for (int x = 0; x < 96; ++x) translucent += data[y * stride + 4 * x + 3] != 255;
    EXPECT_EQ(translucent, 0) << (from_side ? "from the side" : "from above");
    cairo_surface_destroy(ground);
  }
}

}  // namespace
}  // namespace micro3d::render
