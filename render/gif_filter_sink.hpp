#pragma once
// GIF through libavfilter's palettegen and paletteuse (gif_filter_sink.cpp).
#include <memory>
#include <string>

#include "render/frame_sink.hpp"

namespace micro3d::render {

// The filters' options, as FFmpeg's command line spells them.
struct GifFilterOptions {
  std::string palettegen = "max_colors=256:reserve_transparent=1:stats_mode=full";
  std::string paletteuse = "dither=sierra2_4a:diff_mode=none";
};

std::unique_ptr<FrameSink> make_gif_filter_sink(const std::string& path,
                                                const VideoSettings& settings,
                                                const GifFilterOptions& options = {});

}  // namespace micro3d::render
