// Reading videos back with libavformat and libavcodec, for the tests.
#include "tests/render/video_probe.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "render/libav_handles.hpp"

namespace micro3d::render {
namespace {

using av::Input;

Input open_input(const std::string& path) {
  AVFormatContext* raw = nullptr;
  if (int err = avformat_open_input(&raw, path.c_str(), nullptr, nullptr); err < 0) {
    throw std::runtime_error(path + ": cannot open: " + av::error_text(err));
  }
  Input input(raw);
  if (int err = avformat_find_stream_info(raw, nullptr); err < 0) {
    throw std::runtime_error(path + ": cannot read the streams: " + av::error_text(err));
  }
  return input;
}

std::string or_empty(const char* name) {
  return name ? name : "";
}

std::uint64_t big_endian(const unsigned char* bytes, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | bytes[i];
  return value;
}

// Converts a decoded picture to packed RGB24 with the matrix and range it is
// tagged with, as a player would.
void to_rgb(const AVFrame& frame, std::vector<std::uint8_t>& rgb) {
  const int w = frame.width;
  const int h = frame.height;
  av::Scaler scaler(sws_getContext(
      w, h, static_cast<AVPixelFormat>(frame.format), w, h, AV_PIX_FMT_RGB24,
      SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr));
  if (!scaler) throw std::runtime_error("cannot set up the conversion to RGB");
  const int matrix = frame.colorspace == AVCOL_SPC_UNSPECIFIED ? SWS_CS_ITU709
                                                               : static_cast<int>(frame.colorspace);
  const int* coefficients = sws_getCoefficients(matrix);
  const int full_range = frame.color_range == AVCOL_RANGE_JPEG ? 1 : 0;
  sws_setColorspaceDetails(scaler.get(), coefficients, full_range, coefficients, 1, 0, 1 << 16,
                           1 << 16);
  rgb.assign(static_cast<std::size_t>(3) * w * h, 0);
  std::uint8_t* planes[1] = {rgb.data()};
  const int strides[1] = {3 * w};
  sws_scale(scaler.get(), frame.data, frame.linesize, 0, h, planes, strides);
}

}  // namespace

std::vector<std::string> mp4_top_level_boxes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> boxes;
  in.seekg(0, std::ios::end);
  const std::uint64_t file_size = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t offset = 0;
  while (offset + 8 <= file_size) {
    unsigned char header[16];
    in.seekg(static_cast<std::streamoff>(offset));
    if (!in.read(reinterpret_cast<char*>(header), 8)) break;
    std::uint64_t size = big_endian(header, 4);
    std::uint64_t header_size = 8;
    boxes.emplace_back(reinterpret_cast<const char*>(header + 4), 4);
    if (size == 1) {  // a 64-bit size follows the type
      if (!in.read(reinterpret_cast<char*>(header + 8), 8)) break;
      size = big_endian(header + 8, 8);
      header_size = 16;
    } else if (size == 0) {  // the box runs to the end of the file
      break;
    }
    if (size < header_size) break;  // damaged: stop rather than loop
    offset += size;
  }
  return boxes;
}

VideoInfo probe_video(const std::string& path) {
  Input input = open_input(path);
  const int index = av_find_best_stream(input.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw std::runtime_error(path + ": no video stream");
  const AVStream& stream = *input->streams[index];
  const AVCodecParameters& par = *stream.codecpar;

  VideoInfo info;
  info.codec = avcodec_get_name(par.codec_id);
  info.pix_fmt = or_empty(av_get_pix_fmt_name(static_cast<AVPixelFormat>(par.format)));
  info.width = par.width;
  info.height = par.height;
  info.fps = av_q2d(stream.avg_frame_rate);
  info.color_primaries = or_empty(av_color_primaries_name(par.color_primaries));
  info.color_trc = or_empty(av_color_transfer_name(par.color_trc));
  info.colorspace = or_empty(av_color_space_name(par.color_space));
  info.color_range = or_empty(av_color_range_name(par.color_range));

  av::Packet packet(av_packet_alloc());
  std::int64_t ticks = 0;
  while (av_read_frame(input.get(), packet.get()) >= 0) {
    if (packet->stream_index == index) {
      ++info.frames;
      ticks += packet->duration;
    }
    av_packet_unref(packet.get());
  }
  info.packet_duration = static_cast<double>(ticks) * av_q2d(stream.time_base);
  info.duration = stream.duration != AV_NOPTS_VALUE
                      ? static_cast<double>(stream.duration) * av_q2d(stream.time_base)
                      : info.packet_duration;

  const std::vector<std::string> boxes = mp4_top_level_boxes(path);
  for (const std::string& box : boxes) {
    if (box == "moov" || box == "mdat") {
      info.moov_before_mdat = box == "moov";
      break;
    }
  }
  return info;
}

bool decode_frame_rgb(const std::string& path, int index, int& width, int& height,
                      std::vector<std::uint8_t>& rgb) {
  try {
    Input input = open_input(path);
    const AVCodec* decoder = nullptr;
    const int stream = av_find_best_stream(input.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (stream < 0 || !decoder) return false;
    av::CodecContext codec(avcodec_alloc_context3(decoder));
    if (!codec ||
        avcodec_parameters_to_context(codec.get(), input->streams[stream]->codecpar) < 0 ||
        avcodec_open2(codec.get(), decoder, nullptr) < 0) {
      return false;
    }
    av::Packet packet(av_packet_alloc());
    av::Frame frame(av_frame_alloc());
    int seen = 0;
    // True once frame `index` has come out of the decoder and been converted.
    auto drain = [&]() {
      while (avcodec_receive_frame(codec.get(), frame.get()) >= 0) {
        if (seen++ == index) {
          width = frame->width;
          height = frame->height;
          to_rgb(*frame, rgb);
          return true;
        }
        av_frame_unref(frame.get());
      }
      return false;
    };
    while (av_read_frame(input.get(), packet.get()) >= 0) {
      const bool ours = packet->stream_index == stream;
      if (ours && avcodec_send_packet(codec.get(), packet.get()) < 0) return false;
      av_packet_unref(packet.get());
      if (ours && drain()) return true;
    }
    avcodec_send_packet(codec.get(), nullptr);  // the frames the decoder still holds
    return drain();
  } catch (const std::runtime_error&) {
    return false;
  }
}

double psnr_rgb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.empty() || a.size() != b.size()) return 0;
  double squared = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    squared += d * d;
  }
  if (squared == 0) return std::numeric_limits<double>::infinity();
  const double mse = squared / static_cast<double>(a.size());
  return 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace micro3d::render
