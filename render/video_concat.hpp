#pragma once
// Encoded videos joined into one without encoding them again: the reel
// made of clips already rendered (docs/RENDER.md, "Reels").
#include <string>
#include <utility>
#include <vector>

namespace micro3d::render {

// The container of the joined file: libavformat's muxer, the extension the
// temporary file keeps, and the muxer's options (as the format's sink
// writes them: MP4's +faststart).
struct ConcatTarget {
  std::string muxer, extension;
  std::vector<std::pair<std::string, std::string>> muxer_options;
};

// A video to join, and what messages call it (its path when empty).
struct VideoPart {
  std::string path, name;
};

// Writes `parts`' packets one part after another into `path` (complete or
// not at all), each part's timestamps moved to start where the one before
// ended. Every part must have one video stream with the first part's codec,
// frame size, pixel format, time base, frame rate and codec headers (the
// same encoder settings), else BadInput naming the part and what differs.
void concat_videos(const std::vector<VideoPart>& parts, const std::string& path,
                   const ConcatTarget& target);

}  // namespace micro3d::render
