// The video sinks fed with the frames' own colours: H.264 in MP4, VP9 in
// WebM (both yuv420p, BT.709, converted by libswscale) and animated WebP
// (libwebp takes the BGRA frame and converts it itself). GIF needs the whole
// clip before its palette, so it has a sink of its own (gif_sink.cpp).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include "render/frame_sink.hpp"
#include "render/libav_encoder.hpp"
#include "render/libav_handles.hpp"
#include "render/render_error.hpp"
#include "render/video_concat.hpp"
#include "render/video_format.hpp"

namespace micro3d::render {
namespace {

constexpr int kMinSide = 16;
constexpr int kMaxWidth = 7680;  // 8K UHD: beyond it is a mistake, not a video
constexpr int kMaxHeight = 4320;
constexpr int kMaxFps = 240;

// VP9 at constant quality (crf with a bit rate of 0). 32 is libvpx's advice
// for 720p; speed 4 of "good" with row multithreading is about as fast as
// libx264's medium here, where libvpx's own default (1) is several times
// slower for files a few percent smaller.
constexpr std::string_view kVp9Crf = "32";
constexpr std::string_view kVp9Speed = "4";
// libwebp's lossy quality (0..100); 75 is its default.
constexpr std::string_view kWebpQuality = "75";

// x264's own list (x264_preset_names). libx264 only rejects an unknown preset
// deep inside avcodec_open2 with a bare EINVAL, which would make a typo look
// like a codec failure.
constexpr std::array<std::string_view, 10> kPresets{"ultrafast", "superfast", "veryfast", "faster",
                                                    "fast",      "medium",    "slow",     "slower",
                                                    "veryslow",  "placebo"};

void check_size(const std::string& path, const VideoSettings& s) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  if (s.width < kMinSide || s.height < kMinSide || s.width > kMaxWidth || s.height > kMaxHeight) {
    throw BadInput(path + ": video size " + size + " is outside " + std::to_string(kMinSide) + "x" +
                   std::to_string(kMinSide) + " .. " + std::to_string(kMaxWidth) + "x" +
                   std::to_string(kMaxHeight));
  }
  // yuv420p has one chroma sample per 2x2 pixels.
  if (s.width % 2 != 0 || s.height % 2 != 0) {
    throw BadInput(path + ": video size " + size + " must have an even width and height");
  }
  if (s.fps < 1 || s.fps > kMaxFps) {
    throw BadInput(path + ": frame rate " + std::to_string(s.fps) + " is outside 1 .. " +
                   std::to_string(kMaxFps));
  }
}

void check_x264(const std::string& path, const VideoSettings& s) {
  if (s.crf < 0 || s.crf > 51) {
    throw BadInput(path + ": crf " + std::to_string(s.crf) + " is outside 0 .. 51");
  }
  if (std::find(kPresets.begin(), kPresets.end(), s.preset) == kPresets.end()) {
    std::string known;
    for (std::string_view p : kPresets) known += (known.empty() ? "" : ", ") + std::string(p);
    throw BadInput(path + ": unknown x264 preset \"" + s.preset + "\" (known: " + known + ")");
  }
}

EncoderSpec spec_of(VideoFormat format, const VideoSettings& s) {
  switch (format) {
    case VideoFormat::kMp4:
      // moov before mdat (+faststart): browsers start playing before the
      // whole file arrives.
      return {"mp4",
              "libx264",
              ".mp4",
              AV_PIX_FMT_YUV420P,
              true,
              {{"preset", s.preset}, {"crf", std::to_string(s.crf)}},
              {{"movflags", "+faststart"}},
              -1,
              s.encoder_threads};
    case VideoFormat::kWebm:
      return {"webm",
              "libvpx-vp9",
              ".webm",
              AV_PIX_FMT_YUV420P,
              true,
              {{"crf", std::string(kVp9Crf)},
               {"deadline", "good"},
               {"cpu-used", std::string(kVp9Speed)},
               {"row-mt", "1"}},
              {},
              0,
              s.encoder_threads};
    case VideoFormat::kWebp:
      // Each frame lossy. The muxer's loop count (1 by default: play once)
      // goes into the animation's header: 0 loops for ever, as GIFs do.
      return {"webp",         "libwebp_anim",
              ".webp",        AV_PIX_FMT_BGRA,
              false,          {{"quality", std::string(kWebpQuality)}, {"lossless", "0"}},
              {{"loop", "0"}}};
    case VideoFormat::kGif:
      break;
  }
  throw RenderFailure("GIF is written by its own sink");
}

// Frames in, converted to the encoder's pixel format, out through LibavEncoder.
class EncodedSink final : public FrameSink {
 public:
  EncodedSink(const std::string& path, VideoFormat format, const VideoSettings& settings)
      : encoder_(path, settings.width, settings.height, settings.fps, spec_of(format, settings)) {
    const AVPixelFormat out = spec_of(format, settings).pix_fmt;
    if (out == AV_PIX_FMT_BGRA) return;  // copied as it is
    scaler_.reset(sws_getContext(settings.width, settings.height, AV_PIX_FMT_BGRA, settings.width,
                                 settings.height, out, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr,
                                 nullptr, nullptr));
    if (!scaler_) encoder_.fail("cannot set up the BGRA to yuv420p conversion");
    // RGB in is full range by nature; out is BT.709 limited range, matching the tags.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    if (sws_setColorspaceDetails(scaler_.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0) {
      encoder_.fail("cannot set BT.709 coefficients for the conversion");
    }
  }

  void consume(const Image& frame) override {
    encoder_.check_frame(frame);
    AVFrame& picture = encoder_.picture();
    if (scaler_) {
      const std::uint8_t* planes[1] = {frame.pixels.data()};
      const int strides[1] = {frame.stride};
      encoder_.check(sws_scale(scaler_.get(), planes, strides, 0, frame.height, picture.data,
                               picture.linesize),
                     "cannot convert a frame to yuv420p");
    } else {
      for (int y = 0; y < frame.height; ++y)
        std::memcpy(picture.data[0] + static_cast<std::ptrdiff_t>(y) * picture.linesize[0],
                    frame.row(y), static_cast<std::size_t>(4) * frame.width);
    }
    encoder_.send_picture();
  }

  void finish() override { encoder_.finish(); }

 private:
  LibavEncoder encoder_;
  av::Scaler scaler_;
};

// libx264 and the muxers report their settings and statistics at info level;
// a command-line tool keeps stderr for its progress and its one-line errors.
void quiet_libav() {
  av_log_set_level(AV_LOG_ERROR);
}

}  // namespace

std::unique_ptr<FrameSink> make_mp4_sink(const std::string& path, const VideoSettings& settings) {
  quiet_libav();
  check_size(path, settings);
  check_x264(path, settings);
  return std::make_unique<EncodedSink>(path, VideoFormat::kMp4, settings);
}

std::unique_ptr<FrameSink> make_video_sink(const std::string& path, const VideoSettings& settings) {
  const VideoFormat format = video_format_of(path);
  if (format == VideoFormat::kMp4) return make_mp4_sink(path, settings);
  quiet_libav();
  check_size(path, settings);
  if (format == VideoFormat::kGif) return make_gif_sink(path, settings);
  return std::make_unique<EncodedSink>(path, format, settings);
}

void check_joinable(const std::string& path) {
  const VideoFormat format = video_format_of(path);
  if (format != VideoFormat::kMp4 && format != VideoFormat::kWebm)
    throw BadInput(path + ": clips are joined into .mp4 or .webm only");
}

void join_videos(const std::vector<std::string>& parts, const std::string& path,
                 const std::vector<std::string>& names) {
  check_joinable(path);
  quiet_libav();
  // The container's muxer and options, not the encoder: nothing is encoded.
  const EncoderSpec spec = spec_of(video_format_of(path), VideoSettings{});
  std::vector<VideoPart> named;
  for (std::size_t k = 0; k < parts.size(); ++k)
    named.push_back({parts[k], k < names.size() ? names[k] : ""});
  concat_videos(named, path, {spec.muxer, spec.extension, spec.muxer_options});
}

}  // namespace micro3d::render
