// H.264 (libx264) in MP4 through libavcodec and libavformat.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "render/frame_sink.hpp"
#include "render/output_target.hpp"
#include "render/render_error.hpp"

#include "render/libav_handles.hpp"

namespace micro3d::render {
namespace {

constexpr int kMinSide = 16;
constexpr int kMaxWidth = 7680;  // 8K UHD: beyond it is a mistake, not a video
constexpr int kMaxHeight = 4320;
constexpr int kMaxFps = 240;

// x264's own list (x264_preset_names). libx264 only rejects an unknown preset
// deep inside avcodec_open2 with a bare EINVAL, which would make a typo look
// like a codec failure.
constexpr std::array<std::string_view, 10> kPresets{"ultrafast", "superfast", "veryfast", "faster",
                                                    "fast",      "medium",    "slow",     "slower",
                                                    "veryslow",  "placebo"};

void check_settings(const std::string& path, const VideoSettings& s) {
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
  if (s.crf < 0 || s.crf > 51) {
    throw BadInput(path + ": crf " + std::to_string(s.crf) + " is outside 0 .. 51");
  }
  if (std::find(kPresets.begin(), kPresets.end(), s.preset) == kPresets.end()) {
    std::string known;
    for (std::string_view p : kPresets) known += (known.empty() ? "" : ", ") + std::string(p);
    throw BadInput(path + ": unknown x264 preset \"" + s.preset + "\" (known: " + known + ")");
  }
}

class Mp4Sink final : public FrameSink {
 public:
  Mp4Sink(const std::string& path, const VideoSettings& settings)
      : settings_(settings), file_(create_output(path, ".mp4")) {
    check_settings(path, settings);
    // "file:" keeps a name with a colon in it from being taken for a protocol.
    const std::string url = "file:" + file_->temporary_path();
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) fail("this libavcodec has no libx264 encoder");

    AVFormatContext* output = nullptr;
    check(avformat_alloc_output_context2(&output, nullptr, "mp4", url.c_str()),
          "cannot set up the MP4 muxer");
    output_.reset(output);

    codec_.reset(avcodec_alloc_context3(codec));
    if (!codec_) fail("cannot allocate the encoder");
    AVCodecContext& c = *codec_;
    c.width = settings.width;
    c.height = settings.height;
    c.time_base = AVRational{1, settings.fps};
    c.framerate = AVRational{settings.fps, 1};
    c.sample_aspect_ratio = AVRational{1, 1};
    c.pix_fmt = AV_PIX_FMT_YUV420P;
    c.color_primaries = AVCOL_PRI_BT709;
    c.color_trc = AVCOL_TRC_BT709;
    c.colorspace = AVCOL_SPC_BT709;
    c.color_range = AVCOL_RANGE_MPEG;
    // MP4 keeps SPS/PPS in the avcC box rather than in the stream.
    if (output_->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(av_opt_set(c.priv_data, "preset", settings.preset.c_str(), 0), "cannot set the preset");
    check(av_opt_set_double(c.priv_data, "crf", settings.crf, 0), "cannot set the crf");
    check(avcodec_open2(&c, codec, nullptr), "cannot open the H.264 encoder");

    stream_ = avformat_new_stream(output_.get(), nullptr);
    if (!stream_) fail("cannot add the video stream");
    // The muxer may refine the time base; packets are rescaled to whatever it
    // chose, and avg_frame_rate is what players report as the frame rate.
    stream_->time_base = c.time_base;
    stream_->avg_frame_rate = c.framerate;
    check(avcodec_parameters_from_context(stream_->codecpar, &c), "cannot describe the stream");

    frame_.reset(av_frame_alloc());
    packet_.reset(av_packet_alloc());
    if (!frame_ || !packet_) fail("cannot allocate a frame");
    frame_->format = c.pix_fmt;
    frame_->width = c.width;
    frame_->height = c.height;
    check(av_frame_get_buffer(frame_.get(), 0), "cannot allocate a frame");

    scaler_.reset(sws_getContext(c.width, c.height, AV_PIX_FMT_BGRA, c.width, c.height,
                                 AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr,
                                 nullptr, nullptr));
    if (!scaler_) fail("cannot set up the BGRA to yuv420p conversion");
    // RGB in is full range by nature; out is BT.709 limited range, matching the tags above.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    if (sws_setColorspaceDetails(scaler_.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16) < 0) {
      fail("cannot set BT.709 coefficients for the conversion");
    }

    // Opened last so that a bad size or preset never creates a file.
    if (int err = avio_open(&output_->pb, url.c_str(), AVIO_FLAG_WRITE); err < 0) {
      throw BadInput(file_->path() + ": cannot create the file: " + av::error_text(err));
    }
    AVDictionary* options = nullptr;
    // moov before mdat: browsers can start playing before the whole file arrives.
    av_dict_set(&options, "movflags", "+faststart", 0);
    const int err = avformat_write_header(output_.get(), &options);
    av_dict_free(&options);
    check(err, "cannot write the MP4 header");
  }

  void consume(const Image& frame) override {
    if (finished_) fail("a frame came after finish()");
    if (frame.width != settings_.width || frame.height != settings_.height) {
      fail("a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
           " came for a video of " + std::to_string(settings_.width) + "x" +
           std::to_string(settings_.height));
    }
    // sws_scale reads the rows through a bare pointer.
    if (frame.stride < 4 * frame.width ||
        frame.pixels.size() < static_cast<std::size_t>(frame.stride) * frame.height) {
      fail("a frame's rows do not fit in its pixel buffer");
    }
    // The encoder may still hold a reference to the last picture.
    check(av_frame_make_writable(frame_.get()), "cannot reuse the frame buffer");
    const std::uint8_t* planes[1] = {frame.pixels.data()};
    const int strides[1] = {frame.stride};
    check(
        sws_scale(scaler_.get(), planes, strides, 0, frame.height, frame_->data, frame_->linesize),
        "cannot convert a frame to yuv420p");
    frame_->pts = next_pts_++;
    encode(frame_.get());
  }

  void finish() override {
    if (finished_) return;
    encode(nullptr);  // drains the frames libx264 holds for lookahead and B-frames
    check(av_write_trailer(output_.get()), "cannot finish the MP4 file");
    check(avio_closep(&output_->pb), "cannot close the file");
    file_->commit();
    finished_ = true;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw RenderFailure(file_->path() + ": " + what);
  }
  void check(int code, const std::string& what) const {
    if (code < 0) fail(what + ": " + av::error_text(code));
  }

  // Sends `frame` (nullptr: end of stream) and writes every packet ready.
  void encode(const AVFrame* frame) {
    check(avcodec_send_frame(codec_.get(), frame), "cannot encode a frame");
    for (;;) {
      const int err = avcodec_receive_packet(codec_.get(), packet_.get());
      if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
      check(err, "cannot encode a frame");
      // Every frame lasts one tick of 1/fps. The last packet's duration decides
      // whether the file lasts exactly frames/fps, so it is never left unset.
      if (packet_->duration == 0) packet_->duration = 1;
      av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      check(av_interleaved_write_frame(output_.get(), packet_.get()), "cannot write a frame");
    }
  }

  VideoSettings settings_;
  // Declared first so it outlives output_: the file is closed before removal.
  std::unique_ptr<AtomicFile> file_;
  av::Output output_;
  av::CodecContext codec_;
  AVStream* stream_ = nullptr;  // owned by output_
  av::Frame frame_;
  av::Packet packet_;
  av::Scaler scaler_;
  std::int64_t next_pts_ = 0;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<FrameSink> make_mp4_sink(const std::string& path, const VideoSettings& settings) {
  // libx264 and the muxer report their settings and statistics at info level;
  // a command-line tool keeps stderr for its progress and its one-line errors.
  av_log_set_level(AV_LOG_ERROR);
  return std::make_unique<Mp4Sink>(path, settings);
}

}  // namespace micro3d::render
