// The cameras of render/camera_path.hpp on constructed skirmishes whose
// geometry is known: what each mode looks at, from where and how far.
#include "render/camera_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/playback.hpp"
#include "render/render_error.hpp"
#include "render/style.hpp"
#include "replays/replay.hpp"
#include "tests/render/two_unit_replay.hpp"

namespace micro3d::render {
namespace {

constexpr double kDegrees = std::numbers::pi / 180;
constexpr int kFps = 30;
constexpr double kSpeed = 1;  // one game second per video second

// Unit 0 flies along +x at 100 units/s from (500, 1000, 300); unit 1 stands
// at (1500, 1000, 100); `seconds` of game time at 10 Hz.
replay::Replay constructed(double seconds) {
  return test::two_unit_replay("cameras", seconds, {3000, 2000, 500}, [](int t, replay::Frame& f) {
    f.px[0] = 500 + 10.0 * t, f.py[0] = 1000, f.pz[0] = 300;
    f.vx[0] = 100, f.hx[0] = 1;
    f.px[1] = 1500, f.py[1] = 1000, f.pz[1] = 100;
    f.hx[1] = -1;
  });
}

CameraStyle style_of(CameraMode mode) {
  CameraStyle s;
  s.mode = mode;
  s.min_radius = 1;  // framing from the units alone
  return s;
}

// How far `look` puts the eye for a framed sphere of `radius`.
double distance_for(const CameraStyle& s, double radius) {
  return std::max(radius * s.margin, s.min_radius) / std::sin(s.fov_degrees * kDegrees / 2);
}

Eigen::Vector3d direction(double elevation_degrees, double azimuth_degrees) {
  const double e = elevation_degrees * kDegrees, a = azimuth_degrees * kDegrees;
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

class CameraTest : public ::testing::Test {
 protected:
  replay::Replay replay_ = constructed(10);
  Playback playback_{replay_, RenderStyle{}};
  const int frames_ = static_cast<int>(playback_.duration() * kFps / kSpeed) + 1;

  CameraPath path(const CameraStyle& style) {
    return CameraPath(style, playback_, kFps, kSpeed, frames_);
  }
};

// Over the whole skirmish unit 0 covers x 500..1500 at z 300 and unit 1
// stands at (1500, 1000, 100): the box (500..1500, 1000, 100..300).
const Eigen::Vector3d kWholeCentre{1000, 1000, 200};
const double kWholeRadius = std::hypot(500.0, 100.0);

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance) {
  EXPECT_LT((a - b).norm(), tolerance) << a.transpose() << " vs " << b.transpose();
}

TEST_F(CameraTest, TopLooksStraightDownOnTheWholeSkirmish) {
  const CameraStyle s = style_of(CameraMode::kTop);
  const CameraPath p = path(s);
  const double d = distance_for(s, kWholeRadius);
  for (int frame : {0, frames_ / 2, frames_ - 1}) {
    const Camera& c = p.at(frame);
    expect_near(c.target, kWholeCentre, 1e-9);
    EXPECT_NEAR((c.eye - c.target).norm(), d, 1e-9);
    EXPECT_NEAR(c.eye.z() - c.target.z(), d, 1e-6 * d);  // 89.999 degrees up
    EXPECT_NEAR(c.eye.x(), c.target.x(), 1e-9);
    EXPECT_LT(c.eye.y(), c.target.y());  // from just south: +y is up on screen
  }
}

TEST_F(CameraTest, SideLooksNorthFromJustAboveTheGround) {
  const CameraStyle s = style_of(CameraMode::kSide);
  const CameraPath p = path(s);
  const Camera& c = p.at(frames_ / 3);
  const double d = distance_for(s, kWholeRadius);
  expect_near(c.target, kWholeCentre, 1e-9);
  expect_near(c.eye, kWholeCentre + d * direction(2, -90), 1e-9);
  EXPECT_NEAR(c.eye.x(), c.target.x(), 1e-9);
  EXPECT_NEAR(c.target.y() - c.eye.y(), d * std::cos(2 * kDegrees), 1e-9);
}

TEST_F(CameraTest, IsoLooksAlongTheCubeDiagonal) {
  const CameraStyle s = style_of(CameraMode::kIso);
  const CameraPath p = path(s);
  const Camera& c = p.at(0);
  expect_near(c.target, kWholeCentre, 1e-9);
  // 35.264 degrees up and 45 around: the view of a cube's corner, (1, -1, 1).
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, -1, 1).normalized();
  expect_near((c.eye - c.target).normalized(), diagonal, 1e-5);
  EXPECT_NEAR((c.eye - c.target).norm(), distance_for(s, kWholeRadius), 1e-9);
}

TEST_F(CameraTest, OrbitCirclesAtItsRateAndKeepsItsElevation) {
  CameraStyle s = style_of(CameraMode::kOrbit);
  s.orbit_degrees_per_second = 6;
  const CameraPath p = path(s);
  auto azimuth = [&](int frame) {
    const Eigen::Vector3d v = p.at(frame).eye - p.at(frame).target;
    return std::atan2(v.y(), v.x()) / kDegrees;
  };
  auto elevation = [&](int frame) {
    const Eigen::Vector3d v = p.at(frame).eye - p.at(frame).target;
    return std::asin(v.z() / v.norm()) / kDegrees;
  };
  EXPECT_NEAR(azimuth(0), s.azimuth_degrees, 1e-9);
  // 6 degrees per video second: 30 degrees after 5 s (150 frames).
  EXPECT_NEAR(azimuth(5 * kFps), s.azimuth_degrees + 30, 1e-9);
  EXPECT_NEAR(elevation(0), s.elevation_degrees, 1e-9);
  EXPECT_NEAR(elevation(5 * kFps), s.elevation_degrees, 1e-9);
}

TEST_F(CameraTest, FollowKeepsTheUnitAtTheCentre) {
  CameraStyle s = style_of(CameraMode::kFollow);
  s.follow_unit = 1;
  s.min_radius = 300;  // the framed radius when following
  const CameraPath p = path(s);
  const Eigen::Vector3d standing{1500, 1000, 100};
  for (int frame : {0, 100, frames_ - 1}) {
    const Camera& c = p.at(frame);
    expect_near(c.target, standing, 1e-9);
    expect_near(c.eye, standing + distance_for(s, 300) * direction(35, -60), 1e-9);
  }
  // A moving unit is followed smoothly: exact at the start, then, settled,
  // trailing it by about smoothing_seconds of its flight (100 units/s).
  s.follow_unit = 0;
  const CameraPath moving = path(s);
  expect_near(moving.at(0).target, {500, 1000, 300}, 1e-9);
  const Camera& late = moving.at(8 * kFps);
  EXPECT_NEAR(500 + 100 * 8.0 - late.target.x(), 100 * s.smoothing_seconds, 5);
  EXPECT_NEAR(late.target.y(), 1000, 1e-9);
  EXPECT_NEAR(late.target.z(), 300, 1e-9);
}

TEST_F(CameraTest, FollowOfAUnitTheReplayLacksIsBadInput) {
  CameraStyle s = style_of(CameraMode::kFollow);
  s.follow_unit = 2;
  EXPECT_THROW(path(s), BadInput);
}

TEST_F(CameraTest, AutoFramesTheLivingUnitsFromTheStyledAngle) {
  const CameraStyle s = style_of(CameraMode::kAuto);
  const CameraPath p = path(s);
  const Camera& c = p.at(0);
  // At t = 0: units at (500, 1000, 300) and (1500, 1000, 100).
  const Eigen::Vector3d centre{1000, 1000, 200};
  expect_near(c.target, centre, 1e-9);
  expect_near(c.eye, centre + distance_for(s, kWholeRadius) * direction(35, -60), 1e-9);
}

}  // namespace
}  // namespace micro3d::render
