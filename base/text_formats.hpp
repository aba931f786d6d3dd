#pragma once
// Small text formats every module writes or reads the same way.
#include <optional>
#include <string>
#include <string_view>

namespace micro3d {

// The shortest decimal that reads back as exactly v ("inf", "-inf", "nan"
// for the non-finite): how every number in micro3d's CSV, JSON and YAML
// output is written.
std::string exact_decimal(double v);

// "WxH" (digits, 'x' or 'X', digits; at most nine digits a side) as two
// integers; nullopt for anything else. Callers check their own ranges.
struct FrameSize {
  int width = 0, height = 0;
};
std::optional<FrameSize> parse_frame_size(std::string_view text);

// A path's extension, lower-cased, with its dot: "out/Fig.SVG" -> ".svg".
std::string lower_extension(const std::string& path);

}  // namespace micro3d
