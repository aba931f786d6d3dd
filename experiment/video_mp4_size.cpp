#include "experiment/video_mp4_size.hpp"

#include <cstdint>
#include <fstream>
#include <vector>

namespace micro3d {
namespace {

std::uint64_t be(const unsigned char* p, int n) {
  std::uint64_t v = 0;
  for (int k = 0; k < n; ++k) v = v << 8 | p[k];
  return v;
}

// The boxes of bytes [begin, end): a container (moov, trak) is searched
// inside; tkhd gives its width and height (16.16 fixed point, at the end).
std::optional<FrameSize> search(const std::vector<unsigned char>& b, std::size_t begin,
                                std::size_t end) {
  while (begin + 8 <= end) {
    std::uint64_t size = be(&b[begin], 4);
    std::size_t header = 8;
    if (size == 1 && begin + 16 <= end) size = be(&b[begin + 8], 8), header = 16;
    if (size == 0) size = end - begin;
    if (size < header || begin + size > end) return std::nullopt;
    const std::string type(reinterpret_cast<const char*>(&b[begin + 4]), 4);
    if (type == "moov" || type == "trak") {
      if (auto s = search(b, begin + header, begin + size)) return s;
    } else if (type == "tkhd" && size >= header + 8) {
      const std::size_t box_end = begin + size;
      const std::uint64_t w = be(&b[box_end - 8], 4) >> 16, h = be(&b[box_end - 4], 4) >> 16;
      if (w > 0 && h > 0) return FrameSize{static_cast<int>(w), static_cast<int>(h)};
    }
    begin += size;
  }
  return std::nullopt;
}

}  // namespace

std::optional<FrameSize> mp4_frame_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  // The boxes up to the moov: with +faststart (render/mp4_sink) it comes
  // first; the media data after it is skipped, not read.
  std::vector<unsigned char> bytes;
  for (;;) {
    unsigned char head[16];
    if (!in.read(reinterpret_cast<char*>(head), 8)) return std::nullopt;
    std::uint64_t size = be(head, 4);
    const std::string type(reinterpret_cast<char*>(head + 4), 4);
    std::size_t header = 8;
    if (size == 1) {
      if (!in.read(reinterpret_cast<char*>(head + 8), 8)) return std::nullopt;
      size = be(head + 8, 8), header = 16;
    }
    if (size < header || size > (std::uint64_t{1} << 40)) return std::nullopt;
    if (type != "moov") {
      in.seekg(static_cast<std::streamoff>(size - header), std::ios::cur);
      continue;
    }
    if (size > (std::uint64_t{64} << 20)) return std::nullopt;
    bytes.assign(head, head + header);
    bytes.resize(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data() + header),
                 static_cast<std::streamsize>(size - header)))
      return std::nullopt;
    return search(bytes, 0, bytes.size());
  }
}

}  // namespace micro3d
