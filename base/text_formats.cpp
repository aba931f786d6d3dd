#include "base/text_formats.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace micro3d {

std::string exact_decimal(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round trip
  return std::string(buffer, r.ptr);
}

std::optional<FrameSize> parse_frame_size(std::string_view text) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  auto side = [](std::string_view digits) -> std::optional<int> {
    if (digits.empty() || digits.size() > 9) return std::nullopt;  // no int overflow
    for (const char c : digits)
      if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    int v = 0;
    std::from_chars(digits.data(), digits.data() + digits.size(), v);
    return v;
  };
  const auto w = side(text.substr(0, x)), h = side(text.substr(x + 1));
  if (!w || !h) return std::nullopt;
  return FrameSize{*w, *h};
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace micro3d
