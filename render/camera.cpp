#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace micro3d::render {

Eigen::Matrix4d view_matrix(const Camera& c) {
  const Eigen::Vector3d forward = (c.target - c.eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // Looking straight down, "up" on screen is +y instead.
  if (std::fabs(forward.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = right.cross(forward);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = true_up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(c.eye);
  m(1, 3) = -true_up.dot(c.eye);
  m(2, 3) = forward.dot(c.eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& c, double aspect) {
  const double f = 1.0 / std::tan(c.fov_y_degrees * std::numbers::pi / 360.0);
  const double n = c.near_plane, fa = c.far_plane;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (fa + n) / (n - fa);
  m(2, 3) = 2 * fa * n / (n - fa);
  m(3, 2) = -1;
  return m;
}

Projected project(const Eigen::Matrix4d& vp, int width, int height, const Eigen::Vector3d& p) {
  const Eigen::Vector4d clip = vp * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  Projected out;
  out.depth = clip.w();
  if (clip.w() <= 1e-9) {
    out.depth = -1;
    return out;
  }
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  out.x = (nx + 1) * 0.5 * width;
  out.y = (1 - ny) * 0.5 * height;
  return out;
}

double drawn_unit_size(const Camera& c, int viewport_height, double size, double min_pixels) {
  const double world_per_pixel = 2 * (c.eye - c.target).norm() *
                                 std::tan(c.fov_y_degrees * std::numbers::pi / 360) /
                                 viewport_height;
  return std::max(size, min_pixels * world_per_pixel);
}

}  // namespace micro3d::render
