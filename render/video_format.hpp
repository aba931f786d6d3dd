#pragma once
// The video formats micro3d-render writes, chosen by the output's extension
// (case-insensitive): .mp4 (H.264), .webm (VP9), .gif (a palette per clip,
// dithered) and .webp (animated WebP). The extension is the whole choice, so
// a name that says GIF never holds H.264; an extension that is none of the
// four is the user's bad input, refused before anything is rendered.
#include <string>
#include <string_view>

#include "base/enum_names.hpp"

namespace micro3d::render {

enum class VideoFormat { kMp4, kWebm, kGif, kWebp };

// The extension without its dot.
inline constexpr EnumNames<VideoFormat, 4> kVideoFormatNames{{{VideoFormat::kMp4, "mp4"},
                                                              {VideoFormat::kWebm, "webm"},
                                                              {VideoFormat::kGif, "gif"},
                                                              {VideoFormat::kWebp, "webp"}}};

// The format `path`'s extension names; throws BadInput (one line naming the
// file and the four extensions) for any other.
VideoFormat video_format_of(const std::string& path);

// ".mp4", ".webm", ".gif", ".webp".
std::string extension_of(VideoFormat format);

// How the format is encoded, for a reel's closing card: "H.264 (libx264)",
// "VP9 (libvpx-vp9)", "GIF (a palette per clip, dithered)", "animated WebP
// (libwebp)".
std::string encoding_of(VideoFormat format);

// GIF and animated WebP are for READMEs, slides and issue trackers, where a
// 720p 30 fps animation is tens of megabytes and plays badly: unless the user
// asks for a size or a rate, they are written 480 pixels wide (the height
// keeping the style's aspect ratio, rounded to even) at 15 frames a second.
inline constexpr int kAnimationDefaultWidth = 480;
inline constexpr int kAnimationDefaultFps = 15;
bool is_animation_format(VideoFormat format);
// The height of a `width`-wide frame with the aspect of `style_w` x `style_h`,
// even and at least 16.
int height_for_width(int width, int style_w, int style_h);

}  // namespace micro3d::render
