// The director camera (render/director.hpp) on constructed skirmishes whose
// events are known, measured with the camera log (render/camera_log.hpp),
// and on the three training maps played by the kiting vultures.
#include <gtest/gtest.h>

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "render/camera_log.hpp"
#include "render/compositor.hpp"
#include "render/director.hpp"
#include "render/hud.hpp"
#include "render/style.hpp"
#include "replays/replay.hpp"
#include "replays/replay_writer.hpp"
#include "tests/cli_runner.hpp"

namespace micro3d::render {
namespace {

const std::string kStyle = MICRO3D_CONFIG_DIR "/render.yaml";

// Three FVultures (side 0) and four FZealots (side 1), `seconds` long at
// 10 Hz. The vultures start together at (5000, 5000, 500); vultures 0 and 1
// then fly apart along -y and +y at `speed` units/s, each chased by two
// zealots 150 behind (inside the vulture's reach), shooting its nearer
// chaser every 1.1 s; vulture 2 stays put and dies at 10 s, zealot 3 at 25 s.
replay::Replay kiting_apart(double seconds, double speed) {
  replay::Replay r;
  r.meta.program = "test";
  r.meta.scenario = "kiting-apart";
  r.meta.seed = 1;
  r.meta.dt = 0.1;
  r.meta.tick_limit = 100000;
  r.meta.world_min = {0, 0, 0};
  r.meta.world_max = {10000, 10000, 1000};
  r.meta.types = {{"FVulture", 80, 64, 160, 1.1, 20}, {"FZealot", 160, 40, 15, 1.24, 32}};
  r.meta.units = {{0, 0}, {0, 0}, {0, 0}, {1, 1}, {1, 1}, {1, 1}, {1, 1}};
  r.meta.sides[0] = {"player", "params", "", ""};
  r.meta.sides[1] = {"opponent", "baseline", "", ""};
  const int n = 7;
  const int frames = static_cast<int>(std::lround(seconds / r.meta.dt)) + 1;
  for (int t = 0; t < frames; ++t) {
    replay::Frame f;
    f.resize(n);
    f.tick = t;
    const double s = t * r.meta.dt;
    const double y = speed * s;
    auto put = [&](int i, double x, double yy, double z, double hy) {
      f.px[i] = x, f.py[i] = yy, f.pz[i] = z, f.hy[i] = hy, f.vy[i] = hy * speed;
      f.hp[i] = r.meta.types[r.meta.units[i].type].max_hp;
      f.alive[i] = 1;
    };
    put(0, 5000, 5000 - 60 - y, 500, -1);
    put(1, 5000, 5000 + 60 + y, 520, 1);
    put(2, 5060, 5000, 480, 1);
    put(3, 4950, 5000 - 60 - y + 150, 450, -1);
    put(4, 5050, 5000 - 60 - y + 170, 460, -1);
    put(5, 4950, 5000 + 60 + y - 150, 450, 1);
    put(6, 5050, 5000 + 60 + y - 170, 460, 1);
    // Vultures 0 and 1 fire every 11 ticks from tick 11 (a cooldown of 1.1 s).
    f.cooldown[0] = f.cooldown[1] = t >= 11 ? 1 - ((t - 11) % 11) / 11.0 : 0;
    if (t >= 100) f.alive[2] = 0, f.hp[2] = 0;
    if (t >= 250) f.alive[3] = 0, f.hp[3] = 0;
    r.frames.push_back(f);
  }
  for (int tick = 11; tick < frames; tick += 11) {
    r.shots.push_back({tick, 0, tick < 250 ? 3 : 4, 20});
    r.shots.push_back({tick, 1, 5, 20});
  }
  for (const replay::Death d : {replay::Death{100, 2}, replay::Death{250, 3}})
    if (d.tick < frames) r.deaths.push_back(d);
  r.summary.ticks = frames - 1;
  r.summary.alive = {3 - (frames > 100), 4 - (frames > 250)};
  r.summary.total_hp = {240, 640};
  return r;
}

// Three FVultures flying apart from (5000, 5000, 500) at `speed` units/s
// along three directions 120 degrees apart, each chased by one FZealot 150
// behind, `seconds` long at 10 Hz, no shots: the default model's zealot-cloud
// in small, where all three kiting vultures live.
replay::Replay three_ways(double seconds, double speed) {
  replay::Replay r = kiting_apart(0, 0);
  r.meta.scenario = "three-ways";
  r.meta.units = {{0, 0}, {0, 0}, {0, 0}, {1, 1}, {1, 1}, {1, 1}};
  r.frames.clear(), r.shots.clear(), r.deaths.clear();
  const int frames = static_cast<int>(std::lround(seconds / r.meta.dt)) + 1;
  for (int t = 0; t < frames; ++t) {
    replay::Frame f;
    f.resize(6);
    f.tick = t;
    const double s = 60 + speed * t * r.meta.dt;
    for (int k = 0; k < 3; ++k) {
      const double a = 2 * M_PI * k / 3;
      const double c = std::cos(a), sn = std::sin(a);
      for (const int i : {k, k + 3}) {
        const double d = i < 3 ? s : s - 150;
        f.px[i] = 5000 + d * c, f.py[i] = 5000 + d * sn, f.pz[i] = 500 + 10 * i;
        f.hx[i] = c, f.hy[i] = sn, f.vx[i] = speed * c, f.vy[i] = speed * sn;
        f.hp[i] = r.meta.types[r.meta.units[i].type].max_hp;
        f.alive[i] = 1;
      }
    }
    r.frames.push_back(f);
  }
  r.summary.ticks = frames - 1;
  r.summary.alive = {3, 3};
  r.summary.total_hp = {240, 480};
  return r;
}

RenderStyle director_style() {
  RenderStyle s = load_style(kStyle);
  s.camera.mode = CameraMode::kDirector;
  s.speed = 1;
  return s;
}

std::vector<CameraLogRow> whole_log(const Clip& clip, const RenderStyle& s) {
  std::vector<CameraLogRow> rows;
  const Viewport full{0, 0, s.width, s.height};
  for (int j = 0; j < clip.frames; ++j)
    for (const CameraLogRow& r : camera_log_rows(0, j, clip, j, full, s)) rows.push_back(r);
  return rows;
}

// The median drawn length of the player units over the whole clip.
double median_player_length(const Clip& clip, const RenderStyle& s) {
  std::vector<double> lengths;
  for (const CameraLogRow& r : whole_log(clip, s))
    if (r.side == 0) lengths.push_back(r.length_px);
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

TEST(Director, NoShotIsShorterThanItsMinimumOrLongerThanItsMaximum) {
  // Short holds make many shots; the default ones too.
  for (const auto& [min_s, max_s] : {std::pair{3.0, 10.0}, {1.0, 2.0}, {0.5, 0.7}}) {
    RenderStyle s = director_style();
    s.camera.director.min_shot_seconds = min_s;
    s.camera.director.max_shot_seconds = max_s;
    const auto clip = make_clip(kiting_apart(40, 100), s);
    const auto& shots = clip->camera->shots();
    ASSERT_FALSE(shots.empty());
    const int min_frames = static_cast<int>(std::lround(min_s * s.fps));
    const int max_frames = static_cast<int>(std::lround(max_s * s.fps));
    EXPECT_EQ(shots.front().first, 0);
    EXPECT_EQ(shots.back().last, clip->frames - 1);
    for (std::size_t k = 0; k < shots.size(); ++k) {
      const int length = shots[k].last - shots[k].first + 1;
      if (k > 0) {
        EXPECT_EQ(shots[k].first, shots[k - 1].last + 1);
      }
      // The clip (1201 frames) is longer than any minimum, and no shot
      // starts within the minimum of its end: the last is as long too.
      EXPECT_GE(length, min_frames) << "shot " << k + 1 << " of " << shots.size();
      // Only the last may pass the maximum, by at most the minimum.
      EXPECT_LE(length, max_frames + (k + 1 == shots.size() ? min_frames : 0)) << "shot " << k + 1;
    }
    if (min_s < 1) {
      EXPECT_GT(shots.size(), 20u) << "short holds make many shots";
    }
    for (int j = 0; j < clip->frames; ++j) {
      const int shot = clip->camera->framing(j).shot;
      EXPECT_GE(j, shots[shot - 1].first);
      EXPECT_LE(j, shots[shot - 1].last);
    }
  }
}

TEST(Director, EveryLivingPlayerUnitIsInsideEveryFrame) {
  const RenderStyle s = director_style();
  const auto clip = make_clip(kiting_apart(40, 100), s);
  int player_rows = 0;
  for (const CameraLogRow& r : whole_log(*clip, s)) {
    if (r.side != 0) continue;
    ++player_rows;
    EXPECT_TRUE(r.inside) << "unit " << r.unit << " at frame " << r.frame << " (" << r.x << ", "
                          << r.y << ")";
  }
  EXPECT_GT(player_rows, 2 * clip->frames);
}

TEST(Director, SplitsTheScreenWhenThePlayerGroupsAreFarApart) {
  const RenderStyle s = director_style();
  const auto clip = make_clip(kiting_apart(40, 100), s);
  // Together at first: one view.
  EXPECT_EQ(clip->camera->framing(0).view_count, 1);
  // 40 s in, vultures 0 and 1 are 8 km apart with their chasers: two views,
  // each with its vulture and both of its chasers, 0 and 1 apart.
  const int last = clip->frames - 1;
  const Framing& f = clip->camera->framing(last);
  ASSERT_EQ(f.view_count, 2);
  ASSERT_EQ(f.unit_view.size(), 7u);
  EXPECT_NE(f.unit_view[0], f.unit_view[1]);
  EXPECT_EQ(f.unit_view[4], f.unit_view[0]);
  EXPECT_EQ(f.unit_view[5], f.unit_view[1]);
  EXPECT_EQ(f.unit_view[6], f.unit_view[1]);
  // Each view is close to its own fight: far closer than one view of both.
  for (int v = 0; v < 2; ++v) {
    const Camera& c = f.views[v].camera;
    EXPECT_LT((c.eye - c.target).norm(), 3000) << "view " << v;
  }
  // The unit's own view puts it inside, drawn larger than the 20-pixel floor.
  for (const CameraLogRow& r : camera_log_rows(0, last, *clip, last, {0, 0, s.width, s.height}, s))
    if (r.side == 0) {
      EXPECT_GT(r.length_px, 2 * s.min_unit_pixels) << "unit " << r.unit;
    }
}

TEST(Director, SplitsTheScreenInThreeWhenThreeGroupsAreFarApart) {
  const RenderStyle s = director_style();
  ASSERT_EQ(s.camera.director.max_views, 3);
  const auto clip = make_clip(three_ways(40, 100), s);
  EXPECT_EQ(clip->camera->framing(0).view_count, 1) << "together at first";
  // 40 s in, the vultures are 7 km apart: three views, thirds of the frame
  // left to right, each with one vulture and its chaser.
  const int last = clip->frames - 1;
  const Framing& f = clip->camera->framing(last);
  ASSERT_EQ(f.view_count, 3);
  ASSERT_EQ(f.unit_view.size(), 6u);
  EXPECT_EQ(std::set<int>(f.unit_view.begin(), f.unit_view.begin() + 3).size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(f.unit_view[k + 3], f.unit_view[k]) << "zealot " << k + 3;
    EXPECT_DOUBLE_EQ(f.views[k].x0, k / 3.0);
    EXPECT_DOUBLE_EQ(f.views[k].x1, (k + 1) / 3.0);
    const Camera& c = f.views[k].camera;
    EXPECT_LT((c.eye - c.target).norm(), 3000) << "view " << k;
  }
  // Each unit inside its own view. With at most two views the same
  // skirmish puts two vultures kilometres apart in one half: every vulture
  // is drawn at least as long with three, and all of them together more
  // than twice as long (the lengths as seen: a vulture flying towards the
  // camera is foreshortened in both).
  RenderStyle two = s;
  two.camera.director.max_views = 2;
  const auto halves = make_clip(three_ways(40, 100), two);
  EXPECT_LE(halves->camera->framing(last).view_count, 2);
  std::array<double, 3> three_long{}, two_long{};
  for (const CameraLogRow& r : camera_log_rows(0, last, *clip, last, {0, 0, s.width, s.height}, s))
    if (r.side == 0) {
      EXPECT_TRUE(r.inside) << "unit " << r.unit;
      three_long[r.unit] = r.length_px;
    }
  for (const CameraLogRow& r :
       camera_log_rows(0, last, *halves, last, {0, 0, s.width, s.height}, two))
    if (r.side == 0) two_long[r.unit] = r.length_px;
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(three_long[k], 0) << "vulture " << k << " is logged";
    EXPECT_GE(three_long[k], two_long[k]) << "vulture " << k;
  }
  EXPECT_GT(three_long[0] + three_long[1] + three_long[2],
            2 * (two_long[0] + two_long[1] + two_long[2]));
}

TEST(Director, FramesTheFightTighterThanTheAutoCamera) {
  RenderStyle s = director_style();
  const auto director = make_clip(kiting_apart(40, 100), s);
  s.camera.mode = CameraMode::kAuto;
  const auto autocam = make_clip(kiting_apart(40, 100), s);
  EXPECT_GT(median_player_length(*director, s), 2 * median_player_length(*autocam, s));
}

TEST(Director, WithinAShotTheCameraMovesSmoothly) {
  const RenderStyle s = director_style();
  const auto clip = make_clip(kiting_apart(40, 100), s);
  for (int j = 1; j < clip->frames; ++j) {
    const Framing& a = clip->camera->framing(j - 1);
    const Framing& b = clip->camera->framing(j);
    if (a.shot != b.shot) continue;
    for (int v = 0; v < b.view_count; ++v) {
      const Camera& ca = a.views[v].camera;
      const Camera& cb = b.views[v].camera;
      const double height =
          2 * (ca.eye - ca.target).norm() * std::tan(ca.fov_y_degrees * M_PI / 360);
      // A frame's step is a small part of what the view shows.
      EXPECT_LT((cb.target - ca.target).norm(), 0.05 * height) << "frame " << j;
    }
  }
}

// Three FVultures in a tight group (40 apart) flying straight along the
// auto camera's first azimuth (-60 degrees), away from where it looks from,
// with one FZealot far off: framed at the floor from every direction alike,
// so only how much of their length a direction shows tells them apart.
replay::Replay flying_by(double seconds) {
  replay::Replay r = kiting_apart(0, 0);
  r.meta.scenario = "flying-by";
  r.meta.units = {{0, 0}, {0, 0}, {0, 0}, {1, 1}};
  r.frames.clear(), r.shots.clear(), r.deaths.clear();
  const double hx = std::cos(-M_PI / 3), hy = std::sin(-M_PI / 3), speed = 60;
  const int frames = static_cast<int>(std::lround(seconds / r.meta.dt)) + 1;
  for (int t = 0; t < frames; ++t) {
    replay::Frame f;
    f.resize(4);
    f.tick = t;
    const double s = speed * t * r.meta.dt;
    for (int i = 0; i < 3; ++i) {
      f.px[i] = 5000 + s * hx + 40 * i, f.py[i] = 5000 + s * hy, f.pz[i] = 500 + 20 * i;
      f.hx[i] = hx, f.hy[i] = hy, f.vx[i] = speed * hx, f.vy[i] = speed * hy;
      f.hp[i] = r.meta.types[0].max_hp, f.alive[i] = 1;
    }
    f.px[3] = 9000, f.py[3] = 9000, f.pz[3] = 500, f.hx[3] = 1;
    f.hp[3] = r.meta.types[1].max_hp, f.alive[3] = 1;
    r.frames.push_back(f);
  }
  r.summary.ticks = frames - 1;
  r.summary.alive = {3, 1};
  r.summary.total_hp = {240, 160};
  return r;
}

// Where every direction frames the group at the floor, the director looks
// at it from the side: its line of sight within 25 degrees of square to the
// heading (the candidates are 45 degrees apart), the vultures drawn a third
// longer or more than when the direction is chosen by distance alone
// (foreshortening_floor 1), whose first shot keeps the first of the
// equals: nose on.
TEST(Director, SeesTheUnitsFromTheSideWhenTheFloorHoldsEveryDirection) {
  RenderStyle s = director_style();
  ASSERT_LT(s.camera.director.foreshortening_floor, 1);
  RenderStyle off = s;
  off.camera.director.foreshortening_floor = 1;
  const auto side = make_clip(flying_by(20), s), on = make_clip(flying_by(20), off);
  EXPECT_GT(median_player_length(*side, s), 1.33 * median_player_length(*on, s));
  const Eigen::Vector2d heading(std::cos(-M_PI / 3), std::sin(-M_PI / 3));
  for (int j = 0; j < side->frames; j += 10) {
    const Camera& c = side->camera->framing(j).views[0].camera;
    const Eigen::Vector2d sight = (c.target - c.eye).head<2>().normalized();
    EXPECT_LT(std::fabs(sight.dot(heading)), std::sin(25 * M_PI / 180)) << "frame " << j;
    // Without it, the first shot (10 s; the next must differ) is nose on.
    if (on->camera->framing(j).shot > 1) continue;
    const Camera& n = on->camera->framing(j).views[0].camera;
    EXPECT_GT(std::fabs((n.target - n.eye).head<2>().normalized().dot(heading)), 0.9)
        << "frame " << j << ": without it, nose on";
  }
}

// A partial style file gets, for each key it leaves out, the value
// configs/render.yaml gives: the code's defaults and the file's agree (the
// numbers; the colours and unit types are the file's to give).
TEST(Director, TheCodesDefaultsAreTheConfigs) {
  const DirectorStyle code;
  const DirectorStyle file = load_style(kStyle).camera.director;
  EXPECT_EQ(code.player_weight, file.player_weight);
  EXPECT_EQ(code.opponent_weight, file.opponent_weight);
  EXPECT_EQ(code.combat_multiplier, file.combat_multiplier);
  EXPECT_EQ(code.reach_factor, file.reach_factor);
  EXPECT_EQ(code.shot_weight, file.shot_weight);
  EXPECT_EQ(code.hit_weight, file.hit_weight);
  EXPECT_EQ(code.death_weight, file.death_weight);
  EXPECT_EQ(code.event_seconds, file.event_seconds);
  EXPECT_EQ(code.frame_threshold, file.frame_threshold);
  EXPECT_EQ(code.min_shot_seconds, file.min_shot_seconds);
  EXPECT_EQ(code.max_shot_seconds, file.max_shot_seconds);
  EXPECT_EQ(code.azimuths, file.azimuths);
  EXPECT_EQ(code.split_penalty, file.split_penalty);
  EXPECT_EQ(code.foreshortening_floor, file.foreshortening_floor);
  EXPECT_EQ(code.max_views, file.max_views);
  EXPECT_EQ(code.reframe_gain, file.reframe_gain);
  EXPECT_EQ(code.event_gain, file.event_gain);
  EXPECT_EQ(code.fill, file.fill);
  EXPECT_EQ(code.bottom_clearance, file.bottom_clearance);
  EXPECT_EQ(code.min_view_height, file.min_view_height);
  EXPECT_EQ(code.pan_seconds, file.pan_seconds);
  EXPECT_EQ(code.cut_distance, file.cut_distance);
  EXPECT_EQ(code.cut_degrees, file.cut_degrees);
  // The camera's, the video's and the scene's numbers too.
  const RenderStyle all_code, all_file = load_style(kStyle);
  const CameraStyle& cc = all_code.camera;
  const CameraStyle& cf = all_file.camera;
  EXPECT_EQ(cc.mode, cf.mode);
  EXPECT_EQ(cc.elevation_degrees, cf.elevation_degrees);
  EXPECT_EQ(cc.azimuth_degrees, cf.azimuth_degrees);
  EXPECT_EQ(cc.fov_degrees, cf.fov_degrees);
  EXPECT_EQ(cc.margin, cf.margin);
  EXPECT_EQ(cc.smoothing_seconds, cf.smoothing_seconds);
  EXPECT_EQ(cc.orbit_degrees_per_second, cf.orbit_degrees_per_second);
  EXPECT_EQ(cc.min_radius, cf.min_radius);
  EXPECT_EQ(all_code.width, all_file.width);
  EXPECT_EQ(all_code.height, all_file.height);
  EXPECT_EQ(all_code.fps, all_file.fps);
  EXPECT_EQ(all_code.speed, all_file.speed);
  EXPECT_EQ(all_code.crf, all_file.crf);
  EXPECT_EQ(all_code.preset, all_file.preset);
  EXPECT_EQ(all_code.encoder_threads, all_file.encoder_threads);
  EXPECT_EQ(all_code.samples, all_file.samples);
  EXPECT_EQ(all_code.hold_seconds, all_file.hold_seconds);
  EXPECT_EQ(all_code.slowmo, all_file.slowmo);
  EXPECT_EQ(all_code.slowmo_seconds, all_file.slowmo_seconds);
  EXPECT_EQ(all_code.grid_step, all_file.grid_step);
  EXPECT_EQ(all_code.trail_seconds, all_file.trail_seconds);
  EXPECT_EQ(all_code.tracer_seconds, all_file.tracer_seconds);
  EXPECT_EQ(all_code.death_flash_seconds, all_file.death_flash_seconds);
  EXPECT_EQ(all_code.min_unit_pixels, all_file.min_unit_pixels);
  EXPECT_EQ(all_code.inset, all_file.inset);
  EXPECT_EQ(all_code.inset_fraction, all_file.inset_fraction);
  EXPECT_EQ(all_code.timeline, all_file.timeline);
  EXPECT_EQ(all_code.rings, all_file.rings);
  EXPECT_EQ(all_code.ring_alpha, all_file.ring_alpha);
  EXPECT_EQ(all_code.ghost_alpha, all_file.ghost_alpha);
}

// A vulture circling (radius 800, 120 units/s) chased by a zealot 0.3 rad
// behind it: everything changes smoothly, nothing enters or leaves.
replay::Replay circling(double seconds) {
  replay::Replay r = kiting_apart(0, 100);
  r.meta.units = {{0, 0}, {1, 1}};
  r.frames.clear();
  r.shots.clear();
  r.deaths.clear();
  const int frames = static_cast<int>(std::lround(seconds / r.meta.dt)) + 1;
  for (int t = 0; t < frames; ++t) {
    replay::Frame f;
    f.resize(2);
    f.tick = t;
    for (int i = 0; i < 2; ++i) {
      const double a = 0.15 * t * r.meta.dt - 0.3 * i;
      f.px[i] = 5000 + 800 * std::cos(a), f.py[i] = 5000 + 800 * std::sin(a);
      f.pz[i] = 500 - 50 * i;
      f.hx[i] = -std::sin(a), f.hy[i] = std::cos(a);
      f.hp[i] = r.meta.types[i].max_hp;
      f.alive[i] = 1;
    }
    r.frames.push_back(f);
  }
  r.summary.ticks = frames - 1;
  r.summary.alive = {1, 1};
  r.summary.total_hp = {80, 160};
  return r;
}

TEST(Director, SmoothingIsTheSameAtAnyFrameRate) {
  RenderStyle s = director_style();
  s.camera.director.min_shot_seconds = s.camera.director.max_shot_seconds = 100;  // one shot
  s.camera.director.min_view_height = 100;  // framed by the units, not the floor
  s.fps = 30;
  const auto at30 = make_clip(circling(20), s);
  s.fps = 60;
  const auto at60 = make_clip(circling(20), s);
  ASSERT_EQ(at30->camera->shots().size(), 1u);
  // The same game time, 1 s after the start and later: within 1% of the view.
  double moved = 0;
  for (int j = 30; j < at30->frames - 1; j += 15) {
    const Camera& a = at30->camera->at(j);
    const Camera& b = at60->camera->at(2 * j);
    const double distance = (a.eye - a.target).norm();
    EXPECT_LT((a.target - b.target).norm(), 0.01 * distance) << "frame " << j;
    EXPECT_NEAR((b.eye - b.target).norm(), distance, 0.01 * distance) << "frame " << j;
    moved = std::max(moved, (a.target - at30->camera->at(30).target).norm());
  }
  EXPECT_GT(moved, 500) << "the camera follows the circling units";
}

TEST(Director, TheSameReplayGivesTheSameLogTwice) {
  const RenderStyle s = director_style();
  std::string text[2];
  for (std::string& t : text) {
    const auto clip = make_clip(kiting_apart(30, 100), s);
    for (const CameraLogRow& r : whole_log(*clip, s)) t += camera_log_line(r);
  }
  EXPECT_EQ(text[0], text[1]);
  EXPECT_GT(text[0].size(), 10000u);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// micro3d-render as a user runs it, twice on one replay: the same video and
// camera log, byte for byte; and the log's rows are what the library says.
TEST(Director, TheProgramWritesTheSameBytesTwice) {
  const std::string replay = test::temp_path("director-bytes.m3r");
  replay::save_replay(replay, kiting_apart(12, 100));
  std::string video[2], log[2];
  for (int k = 0; k < 2; ++k) {
    const std::string out = test::temp_path("director-bytes-" + std::to_string(k) + ".mp4");
    const std::string csv = test::temp_path("director-bytes-" + std::to_string(k) + ".csv");
    const test::CommandResult r =
        test::run_program(MICRO3D_RENDER_BINARY, "video " + replay + " -o " + out +
                                                     " --size 320x180 --quiet --camera-log " + csv);
    ASSERT_EQ(r.code, 0) << r.err;
    video[k] = slurp(out), log[k] = slurp(csv);
  }
  EXPECT_GT(video[0].size(), 1000u);
  EXPECT_EQ(video[0], video[1]);
  EXPECT_EQ(log[0], log[1]);
  EXPECT_EQ(log[0].substr(0, log[0].find('\n') + 1), camera_log_header());
  // 12 s at speed 4, 30 fps: 91 frames; vulture 2 dies in tick 100 and is
  // shown until 10 s, so frames 0 to 74 log 7 units and 75 to 90 six.
  const int rows = static_cast<int>(std::count(log[0].begin(), log[0].end(), '\n')) - 1;
  EXPECT_EQ(rows, 75 * 7 + 16 * 6);
  EXPECT_NE(log[0].find(",player,"), std::string::npos);
}

// --camera-log with no other output writes the log alone, without OpenGL:
// the same bytes as the log of the rendered video, for one clip and for a
// comparison's tiles; and nothing else is written.
TEST(Director, TheLogAloneIsTheRenderedVideosLog) {
  const std::string replay = test::temp_path("director-log-only.m3r");
  replay::save_replay(replay, kiting_apart(12, 100));
  for (const std::string& job : {"video " + replay, "compare " + replay + " " + replay}) {
    const std::string alone = test::temp_path("director-log-alone.csv");
    const std::string rendered = test::temp_path("director-log-rendered.csv");
    const std::string out = test::temp_path("director-log-rendered.mp4");
    const test::CommandResult a = test::run_program(
        MICRO3D_RENDER_BINARY, job + " --size 320x180 --quiet --camera-log " + alone);
    ASSERT_EQ(a.code, 0) << a.err;
    const test::CommandResult b =
        test::run_program(MICRO3D_RENDER_BINARY,
                          job + " --size 320x180 --quiet -o " + out + " --camera-log " + rendered);
    ASSERT_EQ(b.code, 0) << b.err;
    const std::string log = slurp(alone);
    EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 90) << job;
    EXPECT_EQ(log, slurp(rendered)) << job;
    EXPECT_EQ(a.out, "") << job;
  }
}

// A comparison's tiles are side by side already: the director never splits
// one, where the same replay alone is a split screen.
TEST(Director, AComparisonsTilesAreNeverSplit) {
  const std::string replay = test::temp_path("director-compare.m3r");
  replay::save_replay(replay, kiting_apart(30, 100));
  auto views = [&](const std::string& job) {
    const std::string csv = test::temp_path("director-compare.csv");
    const test::CommandResult r =
        test::run_program(MICRO3D_RENDER_BINARY, job + " --frame 29 --quiet -o " +
                                                     test::temp_path("director-compare.png") +
                                                     " --camera-log " + csv);
    EXPECT_EQ(r.code, 0) << r.err;
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::set<std::string> seen;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
      seen.insert(f[4]);
    }
    return seen;
  };
  EXPECT_EQ(views("video " + replay), (std::set<std::string>{"0", "1"}));
  EXPECT_EQ(views("compare " + replay + " " + replay), (std::set<std::string>{"0"}));
}

TEST(Director, BadCameraLogPathsAreBadInput) {
  const std::string replay = test::temp_path("director-bad.m3r");
  replay::save_replay(replay, kiting_apart(2, 100));
  const test::CommandResult r = test::run_program(
      MICRO3D_RENDER_BINARY, "video " + replay + " -o " + test::temp_path("bad.mp4") +
                                 " --quiet --camera-log /nonexistent-folder/log.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-folder/log.csv"), std::string::npos) << r.err;
  const test::CommandResult i = test::run_program(
      MICRO3D_RENDER_BINARY,
      "video " + replay + " -o " + test::temp_path("bad.mp4") + " --quiet --inset corner");
  EXPECT_EQ(i.code, 2);
  EXPECT_EQ(test::lines(i.err), 1) << i.err;
}

// What a camera shows of the player side over a clip: the fraction of
// frames with every living player unit inside, and the median drawn length
// of the player units over every frame.
// Also the fraction with every one inside and clear of the HUD's panel and
// the inset (whose corners cover a unit drawn there).
struct PlayerView {
  double all_inside = 0, all_clear = 0;
  double median_length = 0;
};

PlayerView player_view(const Clip& clip, const RenderStyle& s) {
  std::vector<int> out_of_frame(clip.frames, 0), covered(clip.frames, 0);
  std::vector<double> lengths;
  const HudRect panel = hud_layout(s.width, s.height, s.hud).panel;
  const Viewport inset = inset_viewport({0, 0, s.width, s.height}, s);
  for (const CameraLogRow& r : whole_log(clip, s)) {
    if (r.side != 0) continue;
    lengths.push_back(r.length_px);
    if (!r.inside) out_of_frame[r.frame] += 1;
    const bool under_panel =
        r.x >= panel.x && r.x <= panel.x + panel.w && r.y >= panel.y && r.y <= panel.y + panel.h;
    const bool under_inset = r.x >= inset.x && r.x <= inset.x + inset.width && r.y >= inset.y &&
                             r.y <= inset.y + inset.height;
    if (!r.inside || under_panel || under_inset) covered[r.frame] += 1;
  }
  PlayerView v;
  v.all_inside = double(std::count(out_of_frame.begin(), out_of_frame.end(), 0)) / clip.frames;
  v.all_clear = double(std::count(covered.begin(), covered.end(), 0)) / clip.frames;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  v.median_length = lengths[lengths.size() / 2];
  return v;
}

// --slowmo 4 on kiting_apart: the first shot at 1.1 s and the deaths at 10
// and 25 s slow game time fourfold within 1.5 s of each; elsewhere frames
// step as usual; without it the times are the plain ones.
TEST(SlowMotion, GameTimeSlowsRoundDeathsAndFirstContact) {
  RenderStyle s = director_style();
  s.speed = 4;
  const auto plain = make_clip(kiting_apart(40, 100), s);
  const double step = s.speed / s.fps;
  ASSERT_EQ(plain->frames, 301);  // 40 s at 4x, 30 fps
  for (int j = 0; j + 1 < plain->frames; ++j) EXPECT_NEAR(plain->times[j], j * step, 1e-9);
  EXPECT_DOUBLE_EQ(plain->times.back(), 40);
  s.slowmo = 4;
  const auto slow = make_clip(kiting_apart(40, 100), s);
  auto in_window = [](double t) {
    // Within 1.5 s either way, as frame_times tests it (at a span's very
    // edge a rounding decides, the same way here and there).
    for (double e : {1.1, 10.0, 25.0})
      if (e >= t - 1.5 && e <= t + 1.5) return true;
    return false;
  };
  int slowed = 0;
  for (int j = 0; j + 2 < slow->frames; ++j) {
    const double dt = slow->times[j + 1] - slow->times[j];
    EXPECT_NEAR(dt, in_window(slow->times[j]) ? step / 4 : step, 1e-9) << "t " << slow->times[j];
    slowed += in_window(slow->times[j]);
  }
  // 2.6 + 3 + 3 game seconds slowed: four times their frames.
  EXPECT_NEAR(slowed, 8.6 / (step / 4), 3);
  EXPECT_NEAR(slow->frames, plain->frames + 8.6 / step * 3, 4);
  EXPECT_DOUBLE_EQ(slow->times.back(), 40);
  // The director holds its shots in video seconds, slow motion or not.
  const int min_frames = static_cast<int>(std::lround(s.camera.director.min_shot_seconds * s.fps));
  for (const ShotSpan& shot : slow->camera->shots())
    EXPECT_GE(shot.last - shot.first + 1, min_frames);
}

TEST(SlowMotion, TheProgramSlowsAVideoAndRefusesAComparison) {
  const std::string replay = test::temp_path("slowmo.m3r");
  replay::save_replay(replay, kiting_apart(12, 100));
  const std::string csv = test::temp_path("slowmo.csv");
  const test::CommandResult r = test::run_program(
      MICRO3D_RENDER_BINARY, "video " + replay + " --slowmo 4 --size 320x180 --quiet -o " +
                                 test::temp_path("slowmo.mp4") + " --camera-log " + csv);
  ASSERT_EQ(r.code, 0) << r.err;
  // The log's frames: 12 s at 4x is 91 frames plain; the 2.6 s after the
  // start and the 3 s round the death at 10 s take four times as many.
  std::ifstream in(csv);
  std::string line;
  int last_frame = -1;
  std::getline(in, line);
  while (std::getline(in, line)) last_frame = std::stoi(line.substr(line.find(',') + 1));
  EXPECT_NEAR(last_frame + 1, 91 + (2.6 + 3) / (4.0 / 30) * 3, 4);
  const test::CommandResult c = test::run_program(
      MICRO3D_RENDER_BINARY, "compare " + replay + " " + replay + " --slowmo 2 --quiet -o " +
                                 test::temp_path("slowmo-compare.mp4"));
  EXPECT_EQ(c.code, 2);
  EXPECT_EQ(test::lines(c.err), 1) << c.err;
  EXPECT_NE(c.err.find("--slowmo"), std::string::npos) << c.err;
  const test::CommandResult low =
      test::run_program(MICRO3D_RENDER_BINARY, "video " + replay + " --slowmo 0.5 --quiet -o " +
                                                   test::temp_path("slowmo-low.mp4"));
  EXPECT_EQ(low.code, 2);
  EXPECT_EQ(test::lines(low.err), 1) << low.err;
}

// A PNG as micro3d-render wrote it, and its pixel (x, y) as r, g, b.
struct Png {
  cairo_surface_t* surface;
  explicit Png(const std::string& path)
      : surface(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(surface); }
  bool ok() const { return cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface); }
  int height() const { return cairo_image_surface_get_height(surface); }
  std::array<int, 3> at(int x, int y) const {
    const unsigned char* p =
        cairo_image_surface_get_data(surface) + y * cairo_image_surface_get_stride(surface) + 4 * x;
    return {p[2], p[1], p[0]};
  }
};

// The largest channel difference of two images around (x, y).
int difference_near(const Png& a, const Png& b, double x, double y) {
  int most = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = static_cast<int>(std::lround(x)) + dx,
                py = static_cast<int>(std::lround(y)) + dy;
      if (px < 0 || py < 0 || px >= a.width() || py >= a.height()) continue;
      const auto p = a.at(px, py), q = b.at(px, py);
      for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(p[c] - q[c]));
    }
  return most;
}

// A still at time T is the video's frame at T, pixel for pixel, under the
// shipped style (the director, the inset, the timeline): the video's frame
// is drawn over the framebuffer the one before it left, the still over a
// new one, so nothing of an earlier frame may show (the sky and ground pass
// skips the opaque inset: scene_opaque_test.cpp).
TEST(Director, AStillIsTheVideosFrameExactly) {
  const std::string replay = test::temp_path("director-still.m3r");
  replay::save_replay(replay, kiting_apart(12, 100));
  const std::string frames = test::temp_path("director-still-frames");
  const std::string still = test::temp_path("director-still.png");
  const std::string common = " --size 320x180 --quiet";
  ASSERT_EQ(test::run_program(MICRO3D_RENDER_BINARY,
                              "video " + replay + " --png-frames " + frames + common)
                .code,
            0);
  // Frame 45 at 4x and 30 fps: game time 6 s, after the first deaths.
  ASSERT_EQ(test::run_program(MICRO3D_RENDER_BINARY,
                              "video " + replay + " --frame 6 -o " + still + common)
                .code,
            0);
  const Png a(frames + "/frame-00045.png"), b(still);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  int differing = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) differing += a.at(x, y) != b.at(x, y);
  EXPECT_EQ(differing, 0);
  // And it is not any frame: the one before differs.
  const Png before(frames + "/frame-00044.png");
  ASSERT_TRUE(before.ok());
  int moved = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) moved += a.at(x, y) != before.at(x, y);
  EXPECT_GT(moved, 100);
}

// A unit's row of a camera log: its view, where it is drawn and that
// view's camera (unit -1: not in the log); `views`, the most views a row
// names; `malformed`, the rows without the log's 17 columns.
CameraLogRow logged_unit(const std::string& log, int unit, int& views, int* malformed = nullptr) {
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  CameraLogRow row;
  row.unit = -1;
  views = 1;
  if (malformed) *malformed = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() != 17u) {
      if (malformed) ++*malformed;
      continue;
    }
    views = std::max(views, std::stoi(f[4]) + 1);
    if (std::stoi(f[5]) != unit) continue;
    row.unit = unit;
    row.view = std::stoi(f[4]);
    row.x = std::stod(f[7]), row.y = std::stod(f[8]);
    row.eye = {std::stod(f[11]), std::stod(f[12]), std::stod(f[13])};
    row.target = {std::stod(f[14]), std::stod(f[15]), std::stod(f[16])};
  }
  return row;
}

// --rings at the moment vulture 0 fires (tick 55, at 1x): its reach ring is
// drawn round where the camera log puts it, its cooldown arc is empty, and
// half a cooldown later half full.
TEST(Rings, AShotDrawsTheRingWhereTheCameraLogSaysTheUnitIs) {
  const std::string replay = test::temp_path("rings.m3r");
  replay::save_replay(replay, kiting_apart(12, 100));
  auto still = [&](const std::string& name, double t, bool rings) {
    const std::string png = test::temp_path(name + ".png"), csv = test::temp_path(name + ".csv");
    const test::CommandResult r =
        test::run_program(MICRO3D_RENDER_BINARY,
                          "video " + replay + " --speed 1 --frame " + std::to_string(t) + " -o " +
                              png + " --camera-log " + csv + (rings ? " --rings" : ""));
    EXPECT_EQ(r.code, 0) << r.err;
    return std::pair{png, csv};
  };
  const auto [ringed, log] = still("rings-on", 5.5, true);
  const auto [plain, plain_log] = still("rings-off", 5.5, false);
  const auto [later, later_log] = still("rings-later", 6.05, true);
  const Png a(ringed), b(plain), c(later);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  // Vulture 0's row: where it is, its view and that view's camera.
  int views = 1, malformed = 0;  // of a split screen: every view frames some unit
  CameraLogRow row = logged_unit(log, 0, views, &malformed);
  ASSERT_EQ(malformed, 0);
  ASSERT_EQ(row.unit, 0);
  const RenderStyle s = load_style(kStyle);
  View view;
  view.x0 = double(row.view) / views, view.x1 = double(row.view + 1) / views;
  const Viewport vp = view_viewport({0, 0, a.width(), a.height()}, view);
  Camera camera;
  camera.eye = row.eye, camera.target = row.target, camera.fov_y_degrees = s.camera.fov_degrees;
  const Eigen::Matrix4d m = view_projection(camera, double(vp.width) / vp.height);
  // The unit where the log says: its centre projects there.
  const Eigen::Vector3d unit(5000, 5000 - 60 - 100 * 5.5, 500);
  const Projected centre = project(m, vp.width, vp.height, unit);
  EXPECT_NEAR(vp.x + centre.x, row.x, 0.5);
  EXPECT_NEAR(vp.y + centre.y, row.y, 0.5);
  // Its reach (160) as a ring round it: the ringed still differs from the
  // plain one on the ring, and not halfway between ring and unit.
  const HudLayout layout = hud_layout(a.width(), a.height(), s.hud);
  const HudRect panel = layout.panel, footer = layout.footer;
  const Viewport inset = inset_viewport({0, 0, a.width(), a.height()}, s);
  int on_ring = 0, changed = 0;
  // 64 points round it: parts of the ring pass under the HUD, the inset or
  // out of the unit's view, depending on how the director frames it.
  for (int k = 0; k < 64; ++k) {
    const double angle = 2 * M_PI * k / 64;
    const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0);
    const Projected p = project(m, vp.width, vp.height, unit + 160 * dir);
    const double x = vp.x + p.x, y = vp.y + p.y;
    if (x < vp.x + 2 || x > vp.x + vp.width - 3 || y < 2 || y > vp.height - 3) continue;
    if (x < panel.x + panel.w + 4 && y < panel.y + panel.h + 40) continue;  // under the HUD
    if (y > footer.y - 4) continue;  // the footer's row: behaviour pill and member line
    if (x > inset.x - 4 && y < inset.y + inset.height + 4) continue;  // under the inset
    ++on_ring;
    changed += difference_near(a, b, x, y) >= 12;
  }
  EXPECT_GE(on_ring, 16) << "most of the ring is in the picture";
  EXPECT_GE(changed, on_ring * 9 / 10) << changed << " of " << on_ring;
  // The cooldown arc (radius 16 px at 720p) round the unit: empty right
  // after the shot, half full (0.45 of a turn clockwise from the top) 0.55 s later.
  const double r = 16 * std::min(vp.width, vp.height) / 720.0;
  auto white = [&](const Png& p, double degrees_from_top) {
    const double a = (degrees_from_top - 90) * M_PI / 180;
    // The arc is a thin antialiased line: white at some pixel of the 3 x 3
    // round the point on it.
    const int cx = static_cast<int>(std::lround(row.x + r * std::cos(a)));
    const int cy = static_cast<int>(std::lround(row.y + r * std::sin(a)));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto px = p.at(cx + dx, cy + dy);
        if (px[0] > 200 && px[1] > 200 && px[2] > 200) return true;
      }
    return false;
  };
  EXPECT_FALSE(white(a, 90)) << "just fired: the arc is empty";
  EXPECT_FALSE(white(a, 270));
  // The unit has moved on by then; find it again in the later still's log.
  {
    int later_views = 1;
    const CameraLogRow later_row = logged_unit(later_log, 0, later_views);
    row.x = later_row.x, row.y = later_row.y;
  }
  EXPECT_TRUE(white(c, 90)) << "half recharged: the arc reaches past the right";
  EXPECT_FALSE(white(c, 270)) << "but not round to the left";
}

// Vulture 0 fires at zealot 3 in tick 55 (game time 5.5 s, a video frame
// at 30 fps and 1x): the tracer runs between where the camera log puts the
// two, as the tick began. Against the same replay without that shot the camera and the units
// are the same (the log's bytes: both are framed for being in reach anyway),
// so the stills differ along the segment and nowhere beside it.
TEST(Tracers, AShotDrawsTheTracerBetweenWhereTheCameraLogSaysTheUnitsAre) {
  const std::string replay = test::temp_path("tracer.m3r");
  const std::string unshot = test::temp_path("tracer-unshot.m3r");
  replay::Replay r = kiting_apart(12, 100);
  replay::save_replay(replay, r);
  const auto before = r.shots.size();
  std::erase_if(r.shots, [](const replay::Shot& s) { return s.tick == 55 && s.shooter == 0; });
  ASSERT_EQ(r.shots.size(), before - 1);
  replay::save_replay(unshot, r);
  auto still = [&](const std::string& name, const std::string& path) {
    const std::string png = test::temp_path(name + ".png"), csv = test::temp_path(name + ".csv");
    const test::CommandResult run =
        test::run_program(MICRO3D_RENDER_BINARY, "video " + path + " --speed 1 --frame 5.5 -o " +
                                                     png + " --camera-log " + csv);
    EXPECT_EQ(run.code, 0) << run.err;
    return std::pair{png, csv};
  };
  const auto [traced, log] = still("tracer-on", replay);
  const auto [plain, plain_log] = still("tracer-off", unshot);
  EXPECT_EQ(slurp(log), slurp(plain_log)) << "the same camera, the same units";
  const Png a(traced), b(plain);
  ASSERT_TRUE(a.ok() && b.ok());
  int views = 1;
  const CameraLogRow shooter = logged_unit(log, 0, views);
  const CameraLogRow target = logged_unit(log, 3, views);
  ASSERT_EQ(shooter.unit, 0);
  ASSERT_EQ(target.unit, 3);
  // In the shooter's view, the target's 3D position (from kiting_apart)
  // projects where the log says when both share the view.
  const RenderStyle s = load_style(kStyle);
  View view;
  view.x0 = double(shooter.view) / views, view.x1 = double(shooter.view + 1) / views;
  const Viewport vp = view_viewport({0, 0, a.width(), a.height()}, view);
  Camera camera;
  camera.eye = shooter.eye, camera.target = shooter.target;
  camera.fov_y_degrees = s.camera.fov_degrees;
  const Eigen::Matrix4d m = view_projection(camera, double(vp.width) / vp.height);
  auto at = [&](double t) {
    const double y = 5000 - 60 - 100 * t;
    return std::pair{project(m, vp.width, vp.height, {5000, y, 500}),
                     project(m, vp.width, vp.height, {4950, y + 150, 450})};
  };
  const auto [now_from, now_to] = at(5.5);
  EXPECT_NEAR(vp.x + now_from.x, shooter.x, 0.5);
  EXPECT_NEAR(vp.y + now_from.y, shooter.y, 0.5);
  if (target.view == shooter.view) {
    EXPECT_NEAR(vp.x + now_to.x, target.x, 0.5);
    EXPECT_NEAR(vp.y + now_to.y, target.y, 0.5);
  }
  // The tracer joins where the two were as tick 55 began (the replay's
  // state of tick 54, game time 5.4 s, what the log says at that frame):
  // the shot is fired from there, and the line stays where it was fired.
  const auto [from, to] = at(5.4);
  // Along the middle of the segment (clear of both units' bodies), inside
  // the view and clear of the HUD, the footer and the inset.
  const HudLayout layout = hud_layout(a.width(), a.height(), s.hud);
  const Viewport inset = inset_viewport({0, 0, a.width(), a.height()}, s);
  int on_line = 0, changed = 0, beside = 0;
  for (int k = 0; k <= 20; ++k) {
    const double f = 0.35 + 0.3 * k / 20;
    const double x = vp.x + from.x + f * (to.x - from.x), yy = vp.y + from.y + f * (to.y - from.y);
    if (x < vp.x + 2 || x > vp.x + vp.width - 3 || yy < 2 || yy > vp.height - 3) continue;
    if (x < layout.panel.x + layout.panel.w + 4 && yy < layout.panel.y + layout.panel.h + 40)
      continue;
    if (yy > layout.footer.y - 4) continue;
    if (x > inset.x - 4 && yy < inset.y + inset.height + 4) continue;
    ++on_line;
    changed += difference_near(a, b, x, yy) >= 12;
    // 12 px to the side of the line nothing changed.
    const double nx = -(to.y - from.y), ny = to.x - from.x, len = std::hypot(nx, ny);
    beside += difference_near(a, b, x + 12 * nx / len, yy + 12 * ny / len) >= 12;
  }
  EXPECT_GE(on_line, 8) << "most of the segment is in the picture";
  EXPECT_GE(changed, on_line * 9 / 10) << changed << " of " << on_line;
  EXPECT_LE(beside, on_line / 10) << beside << " of " << on_line;
}

// Issue 18's check: the three training maps with the kiting vultures (seed
// 2, 900 ticks), recorded by micro3d, at the shipped style, under both
// profiles: the shipped default (configs/: FastEcslent's vertical physics,
// where all three vultures live and kite three ways, which the three-view
// split is for) and configs/paper-words (the 3D heading, the model the
// director was first built on). The director keeps every living player unit
// inside at least 95% of the frames and draws them at least twice as long
// (median) as the auto camera. The numbers are docs/RENDER.md's tables.
TEST(DirectorOnTheKitingMaps, KeepsThePlayerUnitsInsideAndTwiceAsLarge) {
  for (const std::string profile : {"", "/paper-words"}) {
    std::printf("profile configs%s\n", profile.c_str());
    for (const std::string map : {"clump-vs-clump", "zealot-cloud", "vulture-cloud"}) {
      const std::string path =
          test::temp_path("kiting-" + map + (profile.empty() ? "" : "-paper-words") + ".m3r");
      const test::CommandResult r =
          test::run("simulate --scenario " + map +
                    " --seed 2 --ticks 900 --params " MICRO3D_CONFIG_DIR
                    "/controllers/kiting.yaml --config-dir " MICRO3D_CONFIG_DIR +
                    profile + " --record " + path);
      ASSERT_EQ(r.code, 0) << r.err;
      RenderStyle s = load_style(kStyle);
      ASSERT_EQ(s.camera.mode, CameraMode::kDirector) << "the shipped default";
      const PlayerView director = player_view(*load_clip(path, s), s);
      s.camera.mode = CameraMode::kAuto;
      const PlayerView autocam = player_view(*load_clip(path, s), s);
      std::printf("| %s | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %.1f px | %.1f px | %.2f |\n",
                  map.c_str(), 100 * director.all_inside, 100 * autocam.all_inside,
                  100 * director.all_clear, 100 * autocam.all_clear, director.median_length,
                  autocam.median_length, director.median_length / autocam.median_length);
      const std::string what = "configs" + profile + " " + map;
      EXPECT_GE(director.all_inside, 0.95) << what;
      EXPECT_GE(director.all_clear, 0.95) << what << ": clear of the HUD and the inset";
      EXPECT_GE(director.median_length, 2 * autocam.median_length) << what;
    }
  }
}

}  // namespace
}  // namespace micro3d::render
