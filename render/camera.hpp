#pragma once
// A perspective camera and the one projection both the GL scene and the 2D
// overlays use, so a marker drawn with cairo lands exactly on its 3D unit.
// World axes: x, y on the ground, z altitude (up).
#include <Eigen/Core>

namespace micro3d::render {

struct Camera {
  Eigen::Vector3d eye{0, -1000, 1000};
  Eigen::Vector3d target{0, 0, 0};
  double fov_y_degrees = 40;
  double near_plane = 1;
  double far_plane = 100000;
};

Eigen::Matrix4d view_matrix(const Camera& camera);
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);
inline Eigen::Matrix4d view_projection(const Camera& camera, double aspect) {
  return projection_matrix(camera, aspect) * view_matrix(camera);
}

// Pixel coordinates (origin top-left, y down, pixel centres at +0.5) of a
// world point in a viewport of width x height; `depth` < 0 behind the camera.
struct Projected {
  double x = 0, y = 0;
  double depth = 0;  // distance along the view direction
};
Projected project(const Eigen::Matrix4d& view_projection, int width, int height,
                  const Eigen::Vector3d& point);

// The length in world units a unit of `size` is drawn with in a viewport
// `viewport_height` pixels tall: its size, or more so that at the camera's
// target distance it is min_pixels long (a skirmish seen whole stays
// legible). The scene and the camera log both use it.
double drawn_unit_size(const Camera& camera, int viewport_height, double size, double min_pixels);

}  // namespace micro3d::render
