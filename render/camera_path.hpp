#pragma once
// The camera of every video frame, computed once for the whole clip so that
// a still at game time T sees exactly what the video shows at T. Modes: auto
// (frames every living unit, moving smoothly), orbit (the same, circling),
// top, side and iso (fixed views of the whole skirmish), follow (one unit).
#include <vector>

#include "render/camera.hpp"
#include "render/playback.hpp"
#include "render/style.hpp"

namespace micro3d::render {

class CameraPath {
 public:
  // Frame j shows game time j * speed / fps; `frames` of them.
  CameraPath(const CameraStyle& style, const Playback& playback, int fps, double speed, int frames);
  const Camera& at(int frame) const;

 private:
  std::vector<Camera> cameras_;
};

}  // namespace micro3d::render
