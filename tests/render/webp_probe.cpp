// Animated WebP read by its RIFF chunks, each frame decoded by libavcodec.
#include "tests/render/webp_probe.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libswscale/swscale.h>
}

#include "render/libav_handles.hpp"

namespace micro3d::render {
namespace {

std::uint32_t le(const std::uint8_t* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = v << 8 | p[i];
  return v;
}

void put_le32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

WebpAnimation read_webp_animation(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  auto fail = [&](const std::string& what) { throw std::runtime_error(path + ": " + what); };
  if (bytes.size() < 12 || std::string(bytes.begin(), bytes.begin() + 4) != "RIFF" ||
      std::string(bytes.begin() + 8, bytes.begin() + 12) != "WEBP")
    fail("not a RIFF WEBP file");
  if (le(&bytes[4], 4) + 8 != bytes.size()) fail("RIFF size is not the file's");
  WebpAnimation a;
  std::size_t at = 12;
  bool have_vp8x = false;
  while (at + 8 <= bytes.size()) {
    const std::string tag(bytes.begin() + at, bytes.begin() + at + 4);
    const std::uint32_t size = le(&bytes[at + 4], 4);
    const std::size_t body = at + 8;
    if (body + size > bytes.size()) fail("chunk " + tag + " runs past the end");
    if (tag == "VP8X" && size >= 10) {
      have_vp8x = true;
      a.animated = (bytes[body] & 0x02) != 0;
      a.canvas_width = static_cast<int>(le(&bytes[body + 4], 3)) + 1;
      a.canvas_height = static_cast<int>(le(&bytes[body + 7], 3)) + 1;
    } else if (tag == "ANIM" && size >= 6) {
      a.loop_count = static_cast<int>(le(&bytes[body + 4], 2));
    } else if (tag == "ANMF" && size >= 16) {
      WebpFrame f;
      f.x = 2 * static_cast<int>(le(&bytes[body], 3));
      f.y = 2 * static_cast<int>(le(&bytes[body + 3], 3));
      f.width = static_cast<int>(le(&bytes[body + 6], 3)) + 1;
      f.height = static_cast<int>(le(&bytes[body + 9], 3)) + 1;
      f.duration_ms = static_cast<int>(le(&bytes[body + 12], 3));
      f.image.assign(bytes.begin() + body + 16, bytes.begin() + body + size);
      // The frame's image chunks: an optional ALPH, then VP8 or VP8L.
      for (std::size_t k = 0; k + 8 <= f.image.size();) {
        const std::string sub(f.image.begin() + k, f.image.begin() + k + 4);
        if (sub == "VP8 " || sub == "VP8L") f.codec = sub;
        k += 8 + ((le(&f.image[k + 4], 4) + 1) & ~1u);
      }
      a.frames.push_back(std::move(f));
    }
    at = body + ((size + 1) & ~1u);  // chunks are padded to even sizes
  }
  if (!have_vp8x) fail("no VP8X chunk");
  return a;
}

bool decode_webp_frame_rgb(const WebpFrame& frame, int& width, int& height,
                           std::vector<std::uint8_t>& rgb) {
  // A still WebP: RIFF, size, WEBP, the frame's image chunks. With an ALPH
  // chunk a still needs a VP8X header too; the frames tested here are opaque.
  std::vector<std::uint8_t> file = {'R', 'I', 'F', 'F'};
  put_le32(file, static_cast<std::uint32_t>(4 + frame.image.size()));
  file.insert(file.end(), {'W', 'E', 'B', 'P'});
  file.insert(file.end(), frame.image.begin(), frame.image.end());

  const AVCodec* decoder = avcodec_find_decoder(AV_CODEC_ID_WEBP);
  if (!decoder) return false;
  av::CodecContext codec(avcodec_alloc_context3(decoder));
  av::Packet packet(av_packet_alloc());
  av::Frame picture(av_frame_alloc());
  if (!codec || !packet || !picture || avcodec_open2(codec.get(), decoder, nullptr) < 0)
    return false;
  if (av_new_packet(packet.get(), static_cast<int>(file.size())) < 0) return false;
  std::copy(file.begin(), file.end(), packet->data);
  if (avcodec_send_packet(codec.get(), packet.get()) < 0 ||
      avcodec_receive_frame(codec.get(), picture.get()) < 0)
    return false;
  width = picture->width;
  height = picture->height;
  av::Scaler scaler(sws_getContext(
      width, height, static_cast<AVPixelFormat>(picture->format), width, height, AV_PIX_FMT_RGB24,
      SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr));
  if (!scaler) return false;
  // libwebp's lossy frames are BT.601, limited range (the VP8 format).
  const int* bt601 = sws_getCoefficients(SWS_CS_ITU601);
  sws_setColorspaceDetails(scaler.get(), bt601, 0, bt601, 1, 0, 1 << 16, 1 << 16);
  rgb.assign(static_cast<std::size_t>(3) * width * height, 0);
  std::uint8_t* planes[1] = {rgb.data()};
  const int strides[1] = {3 * width};
  sws_scale(scaler.get(), picture->data, picture->linesize, 0, height, planes, strides);
  return true;
}

}  // namespace micro3d::render
