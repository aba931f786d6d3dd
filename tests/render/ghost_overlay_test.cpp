// compare --overlay (render/ghost_overlay.hpp) on constructed replays: the
// first replay's units solid, the second's member side at the style's
// ghost_alpha over them, the second's opponents not drawn; the HUD tells
// the first; replays of other set-ups refused with one line and exit 2.
#include "render/ghost_overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/compositor.hpp"
#include "render/gl_context.hpp"
#include "render/playback.hpp"
#include "render/render_error.hpp"
#include "render/style.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"
#include "tests/render/two_unit_replay.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;

const std::string kStyle = MICRO3D_TEST_CONFIG_DIR "/render.yaml";

// One vulture standing at (vulture_x, 1000, 200), one zealot at
// (1400, zealot_y, 100), for 4 s; the member side 0.
replay::Replay still_pair(double vulture_x, double zealot_y, int member) {
  replay::Replay r =
      test::two_unit_replay("ghosts", 4, {2400, 2400, 500}, [&](int, replay::Frame& f) {
        f.px = {vulture_x, 1400}, f.py = {1000, zealot_y}, f.pz = {200, 100};
        f.hx = {1, -1};
      });
  r.meta.member.present = true;
  r.meta.member.id = member;
  r.meta.member.role = member == 1 ? "knee" : "most-damage-done";
  return r;
}

TEST(GhostOverlay, TheSecondsMemberSideJoinsTheFirstsUnitsAndItsOpponentsDoNot) {
  replay::Replay b = still_pair(1100, 1150, 2);
  b.deaths.push_back({20, 0});  // the ghost vulture dies at 2 s
  for (std::size_t t = 20; t < b.frames.size(); ++t) b.frames[t].alive[0] = 0;
  const GhostOverlay g = ghost_overlay(still_pair(900, 1000, 1), "a.m3r", b, "b.m3r");
  ASSERT_EQ(g.merged.meta.units.size(), 3u);
  EXPECT_EQ(g.ghost_first, 2);
  EXPECT_EQ(g.ghost_count, 1);
  EXPECT_EQ(g.merged.meta.units[2].side, 0);
  EXPECT_EQ(g.merged.meta.types[g.merged.meta.units[2].type].name, "FVulture");
  EXPECT_EQ(g.ghost_title, "member 2 (most damage)");
  for (const replay::Frame& f : g.merged.frames) {
    ASSERT_EQ(f.unit_count(), 3);
    EXPECT_EQ(f.px[0], 900);   // the first's vulture
    EXPECT_EQ(f.py[1], 1000);  // the first's zealot, never the second's
    EXPECT_EQ(f.px[2], 1100);  // the second's vulture
  }
  ASSERT_EQ(g.merged.deaths.size(), 1u);
  EXPECT_EQ(g.merged.deaths[0].unit, 2);
  EXPECT_EQ(g.merged.deaths[0].tick, 20);
  EXPECT_EQ(g.host.meta.units.size(), 2u);
}

TEST(GhostOverlay, TheLongerReplayDecidesTheLengthTheShorterHoldsItsEnd) {
  replay::Replay b = still_pair(1100, 1000, 2);
  b.frames.resize(11);  // 1 s
  const GhostOverlay g = ghost_overlay(still_pair(900, 1000, 1), "a.m3r", b, "b.m3r");
  EXPECT_EQ(g.merged.frames.size(), 41u);
  EXPECT_EQ(g.merged.frames.back().px[2], 1100);
  const GhostOverlay h = ghost_overlay(b, "b.m3r", still_pair(900, 1000, 1), "a.m3r");
  ASSERT_EQ(h.merged.frames.size(), 41u);
  EXPECT_EQ(h.merged.frames.back().tick, 40);
  EXPECT_EQ(h.merged.frames.back().px[0], 1100);
}

TEST(GhostOverlay, PlaybackDrawsTheGhostsTranslucentAndTheHudTellsTheFirst) {
  RenderStyle style = load_style(kStyle);
  ASSERT_LT(style.ghost_alpha, 1);
  const auto clip = make_ghost_clip(
      ghost_overlay(still_pair(900, 1000, 1), "a.m3r", still_pair(1100, 1150, 2), "b.m3r"), style);
  SceneFrame scene;
  clip->playback->scene_at(1, scene);
  ASSERT_EQ(scene.units.size(), 3u);
  EXPECT_EQ(scene.units[0].alpha, 1);
  EXPECT_EQ(scene.units[1].alpha, 1);
  EXPECT_EQ(scene.units[2].alpha, style.ghost_alpha);
  EXPECT_EQ(scene.trails[2].alpha, style.ghost_alpha);
  const HudState hud = clip->playback->hud_at(1);
  EXPECT_EQ(hud.units[0], 1) << "the first's player side, not the ghosts";
  EXPECT_EQ(hud.alive[0], 1);
  EXPECT_EQ(hud.side_units[0], "1 FVulture");
  EXPECT_NE(hud.member.find("member 1 (knee)"), std::string::npos) << hud.member;
  EXPECT_NE(hud.member.find("translucent: member 2 (most damage)"), std::string::npos)
      << hud.member;
}

// The pixel (x, y) of a BGRA image, as r, g, b.
std::array<int, 3> rgb(const Image& image, int x, int y) {
  const std::uint8_t* p = image.row(y) + 4 * x;
  return {p[2], p[1], p[0]};
}

TEST(GhostOverlay, TheSecondsUnitsAreDrawnAtTheGhostAlphaOverTheGround) {
  RenderStyle style = load_style(kStyle);
  style.show_hud = false;
  style.trail_seconds = 0;
  style.camera.mode = CameraMode::kTop;
  style.width = 640, style.height = 360;
  style.min_unit_pixels = 40;
  auto gl = create_gl_context("auto");
  // Drawn at ghost_alpha and at 1, the same frame: the ghost's pixel moves
  // from the ground toward the side colour by ghost_alpha of the way.
  auto draw = [&](double alpha, SceneFrame& scene, Camera& camera) {
    RenderStyle s = style;
    s.ghost_alpha = alpha;
    const auto clip = make_ghost_clip(
        ghost_overlay(still_pair(900, 1000, 1), "a.m3r", still_pair(1100, 1150, 2), "b.m3r"), s);
    Compositor compositor(*gl, s, *clip);
    Image image;
    compositor.render({{clip.get(), 10, {0, 0, s.width, s.height}, Label::kNone}}, image);
    camera = clip->camera->at(10);
    clip->playback->scene_at(clip->times[10], scene);
    return image;
  };
  SceneFrame scene;
  Camera camera;
  const Image ghost = draw(style.ghost_alpha, scene, camera);
  const Image solid = draw(1, scene, camera);
  const Image none = draw(0, scene, camera);
  const Eigen::Matrix4d vp = view_projection(camera, double(style.width) / style.height);
  auto pixel_of = [&](const Eigen::Vector3d& p) {
    const Projected q = project(vp, style.width, style.height, p);
    EXPECT_GT(q.depth, 0);
    const int x = static_cast<int>(q.x), y = static_cast<int>(q.y);
    EXPECT_TRUE(x >= 0 && x < style.width && y >= 0 && y < style.height) << x << "," << y;
    return std::pair{std::clamp(x, 0, style.width - 1), std::clamp(y, 0, style.height - 1)};
  };
  // Where the second's zealot stood: ground, in every drawing.
  const auto [gx, gy] = pixel_of({1400, 1150, 100});
  const auto ground = rgb(solid, gx, gy);
  EXPECT_LT(std::abs(ground[2] - ground[0]), 40) << "no zealot of the second replay";
  EXPECT_EQ(rgb(ghost, gx, gy), ground);
  // The first's vulture: the same solid blue in each.
  const auto [ax, ay] = pixel_of(scene.units[0].position);
  EXPECT_EQ(rgb(ghost, ax, ay), rgb(solid, ax, ay));
  EXPECT_EQ(rgb(none, ax, ay), rgb(solid, ax, ay));
  EXPECT_GT(rgb(solid, ax, ay)[2], rgb(solid, ax, ay)[0] + 60) << "blue: the player side";
  // The ghost vulture: drawn at alpha 1 it is the side's blue; at
  // ghost_alpha its pixel moves from what lies under it (alpha 0: ground
  // and shadow) toward that blue by about ghost_alpha of the way. A
  // translucent mesh shows its far faces through its near ones (no sorting
  // within a mesh), so up to 1 - (1 - alpha)^2 of the way.
  const auto [bx, by] = pixel_of(scene.units[2].position);
  const auto full = rgb(solid, bx, by), faint = rgb(ghost, bx, by), under = rgb(none, bx, by);
  EXPECT_GT(full[2], full[0] + 60) << "the ghost drawn at alpha 1 is the side's blue";
  const double a = style.ghost_alpha;
  int measured = 0;
  for (int c = 0; c < 3; ++c) {
    if (std::abs(full[c] - under[c]) < 40) continue;  // too close to measure a share
    ++measured;
    const double share = double(faint[c] - under[c]) / (full[c] - under[c]);
    EXPECT_GE(share, a - 0.1) << "channel " << c << ": " << under[c] << " " << faint[c] << " "
                              << full[c];
    EXPECT_LE(share, 1 - (1 - a) * (1 - a) + 0.1)
        << "channel " << c << ": " << under[c] << " " << faint[c] << " " << full[c];
  }
  EXPECT_GE(measured, 1) << "blue, at least, is far from the ground";
}

TEST(GhostOverlay, AnotherScenarioSeedOrUnitCountIsRefusedNamingBoth) {
  const replay::Replay a = still_pair(900, 1000, 1);
  auto refused = [&](replay::Replay b, const std::string& why) {
    try {
      ghost_overlay(a, "a.m3r", b, "b.m3r");
      ADD_FAILURE() << "accepted: " << why;
    } catch (const BadInput& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("a.m3r"), std::string::npos) << m;
      EXPECT_NE(m.find("b.m3r"), std::string::npos) << m;
      EXPECT_NE(m.find(why), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  };
  replay::Replay other = still_pair(1100, 1000, 2);
  other.meta.scenario = "elsewhere";
  refused(other, "scenarios 'ghosts' and 'elsewhere' differ");
  other = still_pair(1100, 1000, 2);
  other.meta.seed = 9;
  refused(other, "seeds 1 and 9 differ");
  other = still_pair(1100, 1000, 2);
  other.meta.units.push_back({1, 1});
  for (auto& f : other.frames) {
    f.resize(3);
    f.alive = {1, 1, 1};
  }
  refused(other, "unit counts 1 against 1 and 1 against 2 differ");
}

test::CommandResult render(const std::string& args) {
  return test::run_program(MICRO3D_RENDER_BINARY, args);
}

TEST(GhostOverlay, TheProgramWritesTheOverlayAndRefusesOtherSetUpsWithExitTwo) {
  const std::string a = test::temp_path("ghost-a.m3r"), b = test::temp_path("ghost-b.m3r"),
                    c = test::temp_path("ghost-c.m3r");
  replay::save_replay(a, still_pair(900, 1000, 1));
  replay::save_replay(b, still_pair(1100, 1000, 2));
  replay::Replay other = still_pair(1100, 1000, 2);
  other.meta.seed = 5;
  replay::save_replay(c, other);
  const std::string png = test::temp_path("ghost.png");
  fs::remove(png);
  const test::CommandResult ok =
      render("compare --overlay " + a + " " + b + " --frame 1 -o " + png + " --size 320x180");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(png));
  const std::string out = test::temp_path("ghost-refused.png");
  fs::remove(out);
  const test::CommandResult bad =
      render("compare --overlay " + a + " " + c + " --frame 1 -o " + out);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(test::lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("seeds 1 and 5 differ"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out));
  const test::CommandResult three =
      render("compare --overlay " + a + " " + b + " " + b + " --frame 1 -o " + out);
  EXPECT_EQ(three.code, 2);
  EXPECT_EQ(test::lines(three.err), 1) << three.err;
  for (const auto& f : {a, b, c, png}) fs::remove(f);
}

}  // namespace
}  // namespace micro3d::render
