#include "render/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/director.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

constexpr double kDegrees = std::numbers::pi / 180;

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
};

Sphere bounds(const std::vector<Eigen::Vector3d>& points) {
  Sphere s;
  if (points.empty()) return s;
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  s.centre = (lo + hi) / 2;
  for (const auto& p : points) s.radius = std::max(s.radius, (p - s.centre).norm());
  return s;
}

Camera look(const Sphere& s, double elevation, double azimuth, const CameraStyle& style) {
  Camera c;
  c.fov_y_degrees = style.fov_degrees;
  const double radius = std::max(s.radius * style.margin, style.min_radius);
  // Far enough that the sphere fits the narrower (vertical) field of view.
  const double distance = radius / std::sin(style.fov_degrees * kDegrees / 2);
  const Eigen::Vector3d direction(std::cos(elevation) * std::cos(azimuth),
                                  std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  c.target = s.centre;
  c.eye = s.centre + direction * distance;
  c.near_plane = std::max(1.0, distance - 4 * radius);
  c.far_plane = distance + 40 * radius + 20000;
  return c;
}

// Fixed views frame everything that happens in the whole skirmish.
Sphere whole_skirmish(const Playback& playback) {
  std::vector<Eigen::Vector3d> points, all;
  const double step = std::max(playback.replay().meta.dt, playback.duration() / 200);
  for (double t = 0; t <= playback.duration() + 1e-9; t += step) {
    playback.living_positions(t, points);
    all.insert(all.end(), points.begin(), points.end());
  }
  return bounds(all);
}

// The camera of one frame, from the sphere it frames (smoothed and widened
// for the moving modes) or the whole skirmish's (the fixed views).
Camera frame_camera(const CameraStyle& style, const Sphere& framed, const Sphere& whole,
                    double video_t) {
  const double elevation = style.elevation_degrees * kDegrees;
  const double azimuth = style.azimuth_degrees * kDegrees;
  switch (style.mode) {
    case CameraMode::kDirector:  // render/director.cpp
    case CameraMode::kAuto:
    case CameraMode::kFollow:
      return look(framed, elevation, azimuth, style);
    case CameraMode::kOrbit:
      return look(framed, elevation, azimuth + style.orbit_degrees_per_second * kDegrees * video_t,
                  style);
    case CameraMode::kTop:
      return look(whole, 89.999 * kDegrees, -90 * kDegrees, style);
    case CameraMode::kSide:
      return look(whole, 2 * kDegrees, -90 * kDegrees, style);
    case CameraMode::kIso:
      break;
  }
  return look(whole, 35.264 * kDegrees, -45 * kDegrees, style);
}

}  // namespace

CameraPath::CameraPath(const CameraStyle& style, const Playback& playback, int fps,
                       const std::vector<double>& times, double aspect) {
  const int frames = static_cast<int>(times.size());
  if (style.mode == CameraMode::kDirector) {
    Direction d = direct(style, playback, fps, times, aspect);
    framings_ = std::move(d.framings);
    shots_ = std::move(d.shots);
    return;
  }
  const bool follow = style.mode == CameraMode::kFollow;
  const int units = static_cast<int>(playback.replay().meta.units.size());
  if (follow && (style.follow_unit < 0 || style.follow_unit >= units))
    throw BadInput("--follow " + std::to_string(style.follow_unit) +
                   ": the replay has units 0 to " + std::to_string(units - 1));
  const Sphere whole = whole_skirmish(playback);

  // Exponential smoothing per video frame: settles in about smoothing_seconds.
  const double keep = std::exp(-1.0 / (fps * std::max(style.smoothing_seconds, 1e-3)));
  std::vector<Eigen::Vector3d> points;
  Sphere smooth;
  framings_.reserve(frames);
  for (int j = 0; j < frames; ++j) {
    const double t = times[j];
    Sphere target;
    if (follow) {
      target.centre = playback.position_at(style.follow_unit, t);
      target.radius = style.min_radius;
    } else {
      playback.living_positions(t, points);
      target = points.empty() ? smooth : bounds(points);
    }
    if (j == 0) {
      smooth = target;
    } else {
      smooth.centre = keep * smooth.centre + (1 - keep) * target.centre;
      smooth.radius = keep * smooth.radius + (1 - keep) * target.radius;
    }
    // The smoothed sphere lags a moving fight (at 10x, a chase crosses
    // hundreds of units per video second); widen it to hold the units now.
    Sphere framed = smooth;
    if (!follow)
      framed.radius =
          std::max(smooth.radius, (target.centre - smooth.centre).norm() + target.radius);
    Framing f;
    f.views[0].camera = frame_camera(style, framed, whole, static_cast<double>(j) / fps);
    framings_.push_back(std::move(f));
  }
}

std::vector<double> uniform_times(int frames, int fps, double speed) {
  std::vector<double> t(std::max(frames, 0));
  for (int j = 0; j < frames; ++j) t[j] = j * speed / fps;
  return t;
}

std::vector<double> frame_times(const Playback& playback, int fps, double speed,
                                const SlowMotion& slowmo) {
  const double duration = playback.duration();
  std::vector<double> times;
  if (slowmo.factor <= 1) {
    const int frames = static_cast<int>(std::floor(duration / speed * fps + 1e-9)) + 1;
    times = uniform_times(frames, fps, speed);
    times.back() = duration;
    return times;
  }
  // The slowed spans of game time, in order (they may overlap).
  const replay::Replay& r = playback.replay();
  std::vector<double> events;
  for (const replay::Death& d : r.deaths) events.push_back(d.tick * r.meta.dt);
  if (!r.shots.empty()) events.push_back(r.shots.front().tick * r.meta.dt);
  std::sort(events.begin(), events.end());
  auto slowed = [&](double t) {
    const auto it = std::lower_bound(events.begin(), events.end(), t - slowmo.seconds);
    return it != events.end() && *it <= t + slowmo.seconds;
  };
  // Frame by frame; sums of steps, so the same replay always gives the same times.
  for (double t = 0; t < duration - 1e-9;) {
    times.push_back(t);
    t += (slowed(t) ? speed / slowmo.factor : speed) / fps;
  }
  times.push_back(duration);
  return times;
}

const Framing& CameraPath::framing(int frame) const {
  return framings_[std::clamp<int>(frame, 0, static_cast<int>(framings_.size()) - 1)];
}

const Camera& CameraPath::at(int frame) const {
  return framing(frame).views[0].camera;
}

}  // namespace micro3d::render
