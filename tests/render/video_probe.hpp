#pragma once
// Reads back the videos micro3d-render writes, for tests: what the container
// and stream say about themselves, and decoded frames to compare with what
// went in. Uses libavformat/libavcodec, independently of the sinks' code.
#include <cstdint>
#include <string>
#include <vector>

namespace micro3d::render {

struct VideoInfo {
  std::string codec;    // "h264"
  std::string pix_fmt;  // "yuv420p"
  int width = 0;
  int height = 0;
  long frames = 0;                // packets of the video stream, counted by demuxing
  double duration = 0;            // seconds, of the stream (stream duration, else summed packets)
  double packet_duration = 0;     // seconds, the packets' durations added up
  double fps = 0;                 // the stream's average frame rate
  std::string color_primaries;    // "bt709"
  std::string color_trc;          // "bt709"
  std::string colorspace;         // "bt709"
  std::string color_range;        // "tv" (limited) or "pc" (full)
  bool moov_before_mdat = false;  // top-level MP4 boxes: the index comes first
};

// Throws std::runtime_error if the file cannot be opened or has no video stream.
VideoInfo probe_video(const std::string& path);

// Decodes frame `index` (0-based, presentation order) to packed RGB24, rows top
// down without padding, converting with the coefficients and range the stream
// is tagged with (BT.709 when untagged). False if there is no such frame or
// the file cannot be decoded.
bool decode_frame_rgb(const std::string& path, int index, int& width, int& height,
                      std::vector<std::uint8_t>& rgb);

// Peak signal-to-noise ratio in dB over all bytes; infinity for identical
// input, 0 when the sizes differ or are empty.
double psnr_rgb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

// Top-level MP4 box types in file order ("ftyp", "moov", "mdat", ...).
std::vector<std::string> mp4_top_level_boxes(const std::string& path);

}  // namespace micro3d::render
