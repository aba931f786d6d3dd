#include "render/camera_log.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "render/render_error.hpp"

namespace micro3d::render {

std::vector<CameraLogRow> camera_log_rows(int clip_index, int frame, const Clip& clip,
                                          int clip_frame, const Viewport& tile,
                                          const RenderStyle& style) {
  std::vector<CameraLogRow> rows;
  if (clip_frame < 0 || clip_frame >= clip.frames) return rows;
  const double t = clip.times[clip_frame];
  SceneFrame scene;
  clip.playback->scene_at(t, scene);
  const Framing& framing = clip.camera->framing(clip_frame);
  for (int i = 0; i < static_cast<int>(scene.units.size()); ++i) {
    const UnitDraw& u = scene.units[i];
    if (!u.alive) continue;
    CameraLogRow r;
    r.clip = clip_index, r.frame = frame, r.time = t, r.shot = framing.shot, r.unit = i;
    r.side = u.side & 1;
    r.view = framing.unit_view.empty() ? 0 : framing.unit_view[i];
    const View& view = framing.views[std::min(r.view, framing.view_count - 1)];
    const Viewport vp = view_viewport(tile, view);
    const Camera& c = view.camera;
    r.eye = c.eye, r.target = c.target;
    const Eigen::Matrix4d m = view_projection(c, double(vp.width) / vp.height);
    const double half = drawn_unit_size(c, vp.height, u.size, style.min_unit_pixels) / 2;
    const Projected centre = project(m, vp.width, vp.height, u.position);
    const Projected nose = project(m, vp.width, vp.height, u.position + u.heading * half);
    const Projected tail = project(m, vp.width, vp.height, u.position - u.heading * half);
    auto in = [&](const Projected& p) {
      return p.depth > c.near_plane && p.x >= 0 && p.x <= vp.width && p.y >= 0 && p.y <= vp.height;
    };
    if (centre.depth > 0) {
      r.x = vp.x + centre.x, r.y = vp.y + centre.y;
    } else {
      r.x = r.y = -1;
    }
    r.inside = in(centre) && in(nose) && in(tail);
    if (nose.depth > 0 && tail.depth > 0)
      r.length_px = std::hypot(nose.x - tail.x, nose.y - tail.y);
    rows.push_back(r);
  }
  return rows;
}

std::string camera_log_header() {
  return "clip,frame,time,shot,view,unit,side,x,y,inside,length_px,eye_x,eye_y,eye_z,target_x,"
         "target_y,target_z\n";
}

std::string camera_log_line(const CameraLogRow& r) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%d,%d,%.4f,%d,%d,%d,%s,%.2f,%.2f,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n", r.clip,
                r.frame, r.time, r.shot, r.view, r.unit, r.side == 0 ? "player" : "opponent", r.x,
                r.y, r.inside ? 1 : 0, r.length_px, r.eye.x(), r.eye.y(), r.eye.z(), r.target.x(),
                r.target.y(), r.target.z());
  return line;
}

CameraLog::CameraLog(const std::string& path) {
  if (path.empty()) return;
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw BadInput(path + ": is a folder, not a file");
  try {
    file_ = std::make_unique<AtomicFile>(path);
  } catch (const IoError& e) {
    throw BadInput(e.what());
  }
  text_ = camera_log_header();
}

void CameraLog::add(int clip_index, int frame, const Clip& clip, int clip_frame,
                    const Viewport& tile, const RenderStyle& style) {
  if (!file_) return;
  for (const CameraLogRow& r : camera_log_rows(clip_index, frame, clip, clip_frame, tile, style))
    text_ += camera_log_line(r);
}

void CameraLog::finish() {
  if (!file_) return;
  file_->write(text_);
  file_->commit();
  file_.reset();
}

}  // namespace micro3d::render
