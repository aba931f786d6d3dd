// The extension-to-format table of micro3d-render's outputs.
#include "render/video_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>

#include "render/render_error.hpp"

namespace micro3d::render {

VideoFormat video_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::optional<VideoFormat> format =
      ext.size() > 1 ? value_named(kVideoFormatNames, std::string_view(ext).substr(1))
                     : std::nullopt;
  if (!format) {
    throw BadInput(path + ": unknown video format " + (ext.empty() ? "(no extension)" : ext) +
                   "; the extension chooses it: .mp4, .webm, .gif or .webp");
  }
  return *format;
}

std::string extension_of(VideoFormat format) {
  std::string ext(".");
  ext += name_of(kVideoFormatNames, format);
  return ext;
}

bool is_animation_format(VideoFormat format) {
  return format == VideoFormat::kGif || format == VideoFormat::kWebp;
}

int height_for_width(int width, int style_w, int style_h) {
  const long h = (2L * width * style_h + style_w) / (2L * style_w);  // rounded
  return std::max(16, static_cast<int>(h + (h % 2)));
}

std::string encoding_of(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4:
      return "H.264 (libx264)";
    case VideoFormat::kWebm:
      return "VP9 (libvpx-vp9)";
    case VideoFormat::kGif:
      return "GIF (a palette per clip, dithered)";
    case VideoFormat::kWebp:
      return "animated WebP (libwebp)";
  }
  return "";
}

}  // namespace micro3d::render
