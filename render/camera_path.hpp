#pragma once
// The camera of every video frame, computed once for the whole clip so that
// a still at game time T sees exactly what the video shows at T. Modes:
// director (shots chosen by what is interesting, render/director.hpp), auto
// (frames every living unit, moving smoothly), orbit (the same, circling),
// top, side and iso (fixed views of the whole skirmish), follow (one unit).
#include <array>
#include <cstdint>
#include <vector>

#include "render/camera.hpp"
#include "render/playback.hpp"
#include "render/style.hpp"

namespace micro3d::render {

// One view of a frame: its camera and the horizontal span of the tile it
// fills (the director's split screen has two or three side by side).
struct View {
  Camera camera;
  double x0 = 0, x1 = 1;  // fractions of the tile's width
};

struct Framing {
  std::array<View, kMaxViews> views;
  int view_count = 1;
  int shot = 0;  // the director's shot number, from 1; 0 for the other cameras
  // Per unit, the view it is framed in when split; empty: every unit in view 0.
  std::vector<std::uint8_t> unit_view;
};

// A shot of the director: frames first..last (inclusive) seen one way.
struct ShotSpan {
  int first = 0, last = 0;
  int views = 1;
  double azimuth_degrees = 0;
};

// The game time each video frame of a clip shows. Frame j shows j * speed
// / fps, except with slow motion (factor > 1): within slowmo_seconds of game
// time before and after each death and the skirmish's first shot, game time
// passes `factor` times slower. The last frame shows the skirmish's very
// end (its outcome), even when the end falls between two video frames.
struct SlowMotion {
  double factor = 1;  // 1: none
  double seconds = 1.5;
};
std::vector<double> frame_times(const Playback& playback, int fps, double speed,
                                const SlowMotion& slowmo = {});
// Frame j at j * speed / fps for `frames` frames (the tests' constructed clips).
std::vector<double> uniform_times(int frames, int fps, double speed);

class CameraPath {
 public:
  // Frame j shows game time times[j], seen in a tile of width/height
  // `aspect` (the director frames to it).
  CameraPath(const CameraStyle& style, const Playback& playback, int fps,
             const std::vector<double>& times, double aspect = 16.0 / 9.0);
  CameraPath(const CameraStyle& style, const Playback& playback, int fps, double speed, int frames,
             double aspect = 16.0 / 9.0)
      : CameraPath(style, playback, fps, uniform_times(frames, fps, speed), aspect) {}
  // The first view's camera.
  const Camera& at(int frame) const;
  const Framing& framing(int frame) const;
  // The director's shots in order (empty for the other cameras).
  const std::vector<ShotSpan>& shots() const { return shots_; }
  int frames() const { return static_cast<int>(framings_.size()); }

 private:
  std::vector<Framing> framings_;
  std::vector<ShotSpan> shots_;
};

}  // namespace micro3d::render
