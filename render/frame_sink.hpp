#pragma once
// Where rendered frames go: a video file (H.264 in MP4, VP9 in WebM, GIF or
// animated WebP, by its extension), a folder of PNG files, raw RGBA on a
// stream, or one PNG still. Every sink that writes files makes them
// appear only when complete: finish() renames them into place; a sink
// destroyed before finish() removes what it wrote.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace micro3d::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void consume(const Image& frame) = 0;
  virtual void finish() = 0;
};

struct VideoSettings {
  int width = 1280;
  int height = 720;
  int fps = 30;
  int crf = 20;                     // libx264 constant rate factor, 0..51 (MP4 only)
  std::string preset = "veryfast";  // libx264 preset (MP4 only)
  std::string gif_dither = "none";  // paletteuse's dither, one of gif_dithers() (GIF only)
  // The encoder's threads (MP4, WebM): a fixed count, because libx264's
  // bitstream, and the settings it writes into it, depend on the count, and
  // its automatic one follows the machine's cores.
  int encoder_threads = 1;
};

// The video format `path`'s extension names (render/video_format.hpp): .mp4
// (make_mp4_sink), .webm (VP9, constant quality), .gif (make_gif_sink) or
// .webp (animated, lossy, looping). Throws BadInput for another extension,
// a bad size or rate, or a path that cannot be created; RenderFailure if
// the codec fails.
std::unique_ptr<FrameSink> make_video_sink(const std::string& path, const VideoSettings& settings);

// The videos `parts`, each written whole by make_video_sink with the same
// settings, as one video at `path` (.mp4 or .webm, their format): their
// packets copied one part after another, nothing encoded again
// (render/video_concat.hpp). Throws BadInput for another format, or a part
// that cannot be read or differs from the first in its stream.
// `names[k]`, when given, is what a message calls part k.
void join_videos(const std::vector<std::string>& parts, const std::string& path,
                 const std::vector<std::string>& names = {});
// Throws join_videos' BadInput unless `path`'s format can be joined into.
void check_joinable(const std::string& path);

// H.264 (libx264) in MP4: yuv420p, BT.709 (limited range), +faststart.
// Throws BadInput if `path` cannot be created, RenderFailure if the codec fails.
// Whatever `path`'s name.
std::unique_ptr<FrameSink> make_mp4_sink(const std::string& path, const VideoSettings& settings);
// GIF by libavfilter's palettegen and paletteuse: one palette of 255
// colours for the whole clip and a transparent entry for pixels unchanged
// since the last frame; each frame mapped onto it with settings.gif_dither.
// The frames wait in a temporary file until finish(), when the palette is
// known.
std::unique_ptr<FrameSink> make_gif_sink(const std::string& path, const VideoSettings& settings);
// The dithers paletteuse knows, FFmpeg's names.
const std::vector<std::string>& gif_dithers();
// DIR/frame-00000.png, ...; DIR is created if missing (files appear as written;
// the folder is complete when finish() returns).
std::unique_ptr<FrameSink> make_png_frames_sink(const std::string& dir);
// One PNG of the first frame consumed, written atomically.
std::unique_ptr<FrameSink> make_png_still_sink(const std::string& path);
// Raw frames, R G B A bytes, rows top to bottom, no padding, on `stream`.
std::unique_ptr<FrameSink> make_raw_sink(std::FILE* stream);

// Runs `inner` on a thread of its own behind a queue of `depth` frames, so
// that rendering the next frame overlaps encoding this one. consume() copies
// the frame into a free slot (blocking while all are full); an error on the
// encoding thread is rethrown by the next consume() or by finish().
std::unique_ptr<FrameSink> make_threaded_sink(std::unique_ptr<FrameSink> inner, int depth = 4);

}  // namespace micro3d::render
