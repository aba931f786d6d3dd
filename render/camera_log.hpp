#pragma once
// The camera log (--camera-log FILE.csv): what each video frame shows of
// each living unit, the instrument the director's tests and measurements
// use. One row per video frame and living unit of every clip that is
// playing (a held end and the cards are not logged), in frame then clip
// then unit order:
//
//   clip,frame,time,shot,view,unit,side,x,y,inside,length_px,
//   eye_x,eye_y,eye_z,target_x,target_y,target_z
//
// clip: the replay's index in the job (a comparison's tile, a reel's clip);
// frame: the output video frame; time: game seconds; shot: the director's
// shot number (0 for the other cameras); view: the view of a split screen
// the unit is framed in (0 otherwise); side: player or opponent; x, y: its
// projected centre in output pixels; inside: 1 when its drawn length
// (nose and tail) projects inside its view's viewport in front of the
// camera; length_px: its drawn length on screen; then that view's camera.
#include <memory>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "render/compositor.hpp"
#include "render/style.hpp"

namespace micro3d::render {

struct CameraLogRow {
  int clip = 0, frame = 0;
  double time = 0;
  int shot = 0, view = 0, unit = 0, side = 0;
  double x = 0, y = 0;
  bool inside = false;
  double length_px = 0;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero();
};

// The rows of `clip`'s own frame `clip_frame` drawn in `tile` as output
// frame `frame`; none when the clip is holding its end (clip_frame past it).
std::vector<CameraLogRow> camera_log_rows(int clip_index, int frame, const Clip& clip,
                                          int clip_frame, const Viewport& tile,
                                          const RenderStyle& style);

std::string camera_log_header();
std::string camera_log_line(const CameraLogRow& row);

// The log file: created when opened (an unwritable path is bad input before
// anything is rendered), written whole when finished, or never.
class CameraLog {
 public:
  explicit CameraLog(const std::string& path);  // empty: no log
  void add(int clip_index, int frame, const Clip& clip, int clip_frame, const Viewport& tile,
           const RenderStyle& style);
  void finish();

 private:
  std::unique_ptr<AtomicFile> file_;
  std::string text_;
};

}  // namespace micro3d::render
