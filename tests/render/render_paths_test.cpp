// micro3d-render paths (render/paths.hpp): a constructed skirmish whose
// trajectories and deaths are known, drawn and read back.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "render/paths.hpp"
#include "render/style.hpp"
#include "replays/replay.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"

namespace micro3d::render {
namespace {

const std::string kStyle = MICRO3D_CONFIG_DIR "/render.yaml";

// A vulture (side 0) flying along +x at 100 units/s and climbing from 200
// to 800, and a zealot (side 1) standing at (3000, 2500, 100) until it dies
// in tick 60; 10 s at 10 Hz.
replay::Replay flight() {
  replay::Replay r;
  r.meta.program = "test";
  r.meta.scenario = "flight";
  r.meta.seed = 3;
  r.meta.dt = 0.1;
  r.meta.tick_limit = 1000;
  r.meta.world_min = {0, 0, 0};
  r.meta.world_max = {5000, 5000, 1000};
  r.meta.types = {{"FVulture", 80, 64, 160, 1.1, 20}, {"FZealot", 160, 40, 15, 1.24, 32}};
  r.meta.units = {{0, 0}, {1, 1}};
  r.meta.sides[0] = {"player", "params", "", ""};
  r.meta.sides[1] = {"opponent", "baseline", "", ""};
  for (int t = 0; t <= 100; ++t) {
    replay::Frame f;
    f.resize(2);
    f.tick = t;
    f.px[0] = 1000 + 10.0 * t, f.py[0] = 2000, f.pz[0] = 200 + 6.0 * t, f.hx[0] = 1;
    f.px[1] = 3000, f.py[1] = 2500, f.pz[1] = 100, f.hx[1] = -1;
    f.hp = {80, t >= 60 ? 0.0 : 160.0};
    f.alive = {1, static_cast<std::uint8_t>(t >= 60 ? 0 : 1)};
    r.frames.push_back(f);
  }
  r.deaths = {{60, 1}};
  r.summary.ticks = 100;
  r.summary.alive = {1, 0};
  r.summary.total_hp = {80, 160};
  r.summary.winner = 0;
  return r;
}

struct Png {
  cairo_surface_t* surface = nullptr;
  explicit Png(const std::string& bytes) {
    std::size_t offset = 0;
    auto read = [](void* closure, unsigned char* data, unsigned int length) {
      auto* state = static_cast<std::pair<const std::string*, std::size_t*>*>(closure);
      const std::string& s = *state->first;
      std::size_t& at = *state->second;
      if (at + length > s.size()) return CAIRO_STATUS_READ_ERROR;
      std::copy(s.begin() + at, s.begin() + at + length, data);
      at += length;
      return CAIRO_STATUS_SUCCESS;
    };
    std::pair<const std::string*, std::size_t*> state{&bytes, &offset};
    surface = cairo_image_surface_create_from_png_stream(read, &state);
  }
  ~Png() { cairo_surface_destroy(surface); }
  Rgb at(const Eigen::Vector2d& p) const {
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    const unsigned char* q =
        cairo_image_surface_get_data(surface) + y * cairo_image_surface_get_stride(surface) + 4 * x;
    return {q[2] / 255.0, q[1] / 255.0, q[0] / 255.0};
  }
};

double distance(const Rgb& a, const Rgb& b) {
  return std::fabs(a.r - b.r) + std::fabs(a.g - b.g) + std::fabs(a.b - b.b);
}

TEST(Paths, TheDeathIsMarkedWhereTheUnitDiedInBothViews) {
  const RenderStyle s = load_style(kStyle);
  const replay::Replay r = flight();
  const PathsFigure fig = paths_figure(r, s);
  const Png png(draw_paths(r, s, false));
  ASSERT_EQ(cairo_surface_status(png.surface), CAIRO_STATUS_SUCCESS);
  const Eigen::Vector3d died(3000, 2500, 100);
  for (const Eigen::Vector2d& p : {fig.top_at(died), fig.side_at(died)}) {
    // The cross's centre is the opponent's colour; a little off it along
    // its arms too, and beside the arms not.
    EXPECT_LT(distance(png.at(p), s.hud.side_colours[1]), 0.1) << p.transpose();
    EXPECT_LT(distance(png.at(p + Eigen::Vector2d(3, 3)), s.hud.side_colours[1]), 0.1);
    EXPECT_GT(distance(png.at(p + Eigen::Vector2d(5, 0)), s.hud.side_colours[1]), 0.5);
  }
  // Both panels inside the figure, the side view under the top view.
  EXPECT_GT(fig.side.y, fig.top.y + fig.top.h);
  EXPECT_LE(fig.side.y + fig.side.h, fig.height);
  EXPECT_LE(fig.top.x + fig.top.w, fig.width);
}

// A long title (a run's label can be) is set smaller, and shortened with
// "..." past the smallest size, but never cut at the figure's edge.
class PathsTitle : public ::testing::TestWithParam<int> {};

TEST_P(PathsTitle, IsNeverCutAtTheEdge) {
  const RenderStyle s = load_style(kStyle);
  replay::Replay r = flight();
  r.meta.sides[0].label = std::string(GetParam(), 'W');
  const PathsFigure fig = paths_figure(r, s);
  const Png png(draw_paths(r, s, false));
  ASSERT_EQ(cairo_surface_status(png.surface), CAIRO_STATUS_SUCCESS);
  // The title band: ink somewhere along the second line, none in the right
  // margin (a cut title runs to the figure's last column).
  const Rgb background = png.at({2, 2});
  bool ink = false, ink_in_margin = false;
  for (int y = 50; y < 95; ++y) {
    for (int x = 0; x < fig.width; ++x) {
      const bool dark = distance(png.at(Eigen::Vector2d(x + 0.5, y + 0.5)), background) > 0.5;
      ink = ink || dark;
      ink_in_margin = ink_in_margin || (dark && x >= fig.width - 50);
    }
  }
  EXPECT_TRUE(ink);
  EXPECT_FALSE(ink_in_margin);
}
INSTANTIATE_TEST_SUITE_P(Lengths, PathsTitle, ::testing::Values(60, 120, 400));

TEST(Paths, TimeIsColourAlongEachLine) {
  const RenderStyle s = load_style(kStyle);
  const replay::Replay r = flight();
  const PathsFigure fig = paths_figure(r, s);
  const Png png(draw_paths(r, s, false));
  // The vulture's line at 1.5 s and at 8.5 s, in the top view (y 2000)
  // and the side view (its altitude then).
  for (const bool side : {false, true}) {
    auto at = [&](double t) {
      const Eigen::Vector3d p(1000 + 100 * t, 2000, 200 + 60 * t);
      return png.at(side ? fig.side_at(p) : fig.top_at(p));
    };
    EXPECT_LT(distance(at(1.5), paths_colour(s, 0, 0.15)), 0.08) << "pale early";
    EXPECT_LT(distance(at(8.5), paths_colour(s, 0, 0.85)), 0.08) << "deep late";
    EXPECT_GT(distance(at(1.5), at(8.5)), 0.3);
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Paths, TheProgramWritesTheSameSvgAndPngTwiceAndRefusesOtherFiles) {
  const std::string replay = test::temp_path("paths.m3r");
  replay::save_replay(replay, flight());
  for (const std::string ext : {".svg", ".png"}) {
    std::string bytes[2];
    for (int k = 0; k < 2; ++k) {
      const std::string out = test::temp_path("paths-" + std::to_string(k) + ext);
      const test::CommandResult c =
          test::run_program(MICRO3D_RENDER_BINARY, "paths " + replay + " -o " + out);
      ASSERT_EQ(c.code, 0) << c.err;
      bytes[k] = slurp(out);
    }
    EXPECT_GT(bytes[0].size(), 1000u) << ext;
    EXPECT_EQ(bytes[0], bytes[1]) << ext;
    if (ext == ".svg") {
      EXPECT_NE(bytes[0].find("<svg"), std::string::npos);
    }
  }
  const test::CommandResult bad = test::run_program(
      MICRO3D_RENDER_BINARY, "paths " + replay + " -o " + test::temp_path("paths.gif"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(test::lines(bad.err), 1) << bad.err;
  const test::CommandResult missing = test::run_program(
      MICRO3D_RENDER_BINARY, "paths /nonexistent.m3r -o " + test::temp_path("paths.svg"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(test::lines(missing.err), 1) << missing.err;
}

}  // namespace
}  // namespace micro3d::render
