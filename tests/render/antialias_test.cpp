// The scene's antialiasing without multisampling (render/wide_lines.hpp):
// a line covers about one pixel's worth in every column, spread over two
// pixels where its centre falls between them (an aliased line would light
// exactly one pixel fully); a segment that passes behind the eye still
// draws its visible part; and a whole still with the default one sample is
// close to the same still with 4x multisampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/scene_renderer.hpp"
#include "render/style.hpp"

namespace micro3d::render {
namespace {

const std::string kStyle = MICRO3D_TEST_CONFIG_DIR "/render.yaml";
constexpr int kW = 320, kH = 180;

// Looking straight down at the middle of a 2000-wide world from 1000 up.
Camera top_camera() {
  Camera c;
  c.eye = {1000, 999.9, 1000};
  c.target = {1000, 1000, 0};
  return c;
}

Image draw(int samples, const SceneFrame& frame, const Camera& camera) {
  static std::unique_ptr<GlContext> gl = create_gl_context("auto");
  RenderStyle style = load_style(kStyle);
  style.samples = samples;
  WorldBox world;
  world.min = {0, 0, 0}, world.max = {2000, 2000, 500};
  SceneRenderer scene(gl->gl(), kW, kH, style, world);
  scene.clear(true);
  scene.draw(frame, camera, {0, 0, kW, kH}, style.min_unit_pixels);
  Image out;
  scene.read(out);
  return out;
}

// How much `a` differs from `b` at (x, y), in green (0..255).
int diff(const Image& a, const Image& b, int x, int y) {
  return std::abs(int(a.row(y)[4 * x + 1]) - int(b.row(y)[4 * x + 1]));
}

SceneFrame tracer(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  SceneFrame f;
  f.tracers.push_back({from, to, 0, 0});
  return f;
}

TEST(Antialias, ALineCoversAboutOnePixelSpreadWhereItFallsBetween) {
  ASSERT_EQ(load_style(kStyle).samples, 1) << "the default is one sample";
  const Camera camera = top_camera();
  const Image empty = draw(1, {}, camera);
  // A slightly sloping line across the view: its centre crosses pixel rows.
  const Image line = draw(1, tracer({400, 1000, 1}, {1600, 1040, 1}), camera);
  int partial_columns = 0, columns = 0;
  double peak = 0;
  std::vector<double> totals;
  for (int x = 40; x < kW - 40; ++x) {
    std::vector<int> d;
    for (int y = 0; y < kH; ++y) d.push_back(diff(line, empty, x, y));
    const int top = *std::max_element(d.begin(), d.end());
    if (top == 0) continue;
    ++columns;
    peak = std::max<double>(peak, top);
    double total = 0;
    int lit = 0;
    for (int v : d) total += v, lit += v > top / 8;
    totals.push_back(total / top);
    partial_columns += lit >= 2;
  }
  ASSERT_GT(columns, 200) << "the line crosses the view";
  EXPECT_GT(partial_columns, columns / 4) << "coverage spread over two pixels";
  for (double t : totals) {
    EXPECT_GT(t, 0.9) << "about one pixel's worth in each column";
    EXPECT_LT(t, 2.2);
  }
}

TEST(Antialias, ASegmentPassingBehindTheEyeDrawsItsVisiblePart) {
  Camera camera;
  camera.eye = {1000, 0, 200};
  camera.target = {1000, 1000, 200};
  const Image empty = draw(1, {}, camera);
  // From well ahead to behind the eye, off to the right and below the view axis.
  const Image line = draw(1, tracer({1100, 2000, 150}, {1100, -500, 150}), camera);
  int changed_right = 0, changed_left = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (diff(line, empty, x, y) > 8) (x > kW / 2 ? changed_right : changed_left)++;
  EXPECT_GT(changed_right, 40) << "its visible part is drawn";
  EXPECT_EQ(changed_left, 0) << "nothing wraps round from behind the eye";
}

TEST(Antialias, OneSampleIsCloseToFourTimesMultisampling) {
  SceneFrame frame;
  for (int k = 0; k < 12; ++k) {
    UnitDraw u;
    u.position = {700 + 50.0 * k, 900 + 20.0 * (k % 5), 150 + 10.0 * k};
    u.heading = Eigen::Vector3d(std::cos(k), std::sin(k), 0).normalized();
    u.side = k % 2;
    u.mesh = k % 2 ? UnitMesh::kDiamond : UnitMesh::kDart;
    u.size = 60;
    frame.units.push_back(u);
  }
  frame.tracers.push_back({{700, 900, 150}, {1250, 1000, 260}, 0, 0.2});
  Camera camera;
  camera.eye = {600, 300, 700};
  camera.target = {1000, 1000, 150};
  const Image one = draw(1, frame, camera), four = draw(4, frame, camera);
  double squared = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(one.row(y)[4 * x + c]) - four.row(y)[4 * x + c];
        squared += d * d;
      }
  const double psnr = 10 * std::log10(255.0 * 255.0 / (squared / (3.0 * kW * kH)));
  // 34.0 dB here, where 12 units crowd a 320x180 frame (42 dB on a 720p
  // still of clump-vs-clump): the edges differ by a fraction of a pixel.
  EXPECT_GT(psnr, 32.0);
}

}  // namespace
}  // namespace micro3d::render
