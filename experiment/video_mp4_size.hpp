#pragma once
// The frame size of an MP4 file, from its first video track's header box
// (moov/trak/tkhd), read without a codec library: the gallery prints the
// exact `micro3d-render --size` a video was drawn at, which the experiment
// directory records nowhere else, and `experiment/` does not link FFmpeg.
#include <optional>
#include <string>

#include "base/text_formats.hpp"

namespace micro3d {

// nullopt for a file that is missing, not MP4 or has no sized track.
std::optional<FrameSize> mp4_frame_size(const std::string& path);

}  // namespace micro3d
