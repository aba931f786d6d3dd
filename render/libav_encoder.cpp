// One encoder into one file through libavcodec and libavformat.
#include "render/libav_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

#include "render/output_target.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {

LibavEncoder::LibavEncoder(const std::string& path, int width, int height, int fps,
                           const EncoderSpec& spec)
    : file_(create_output(path, spec.extension)) {
  // "file:" keeps a name with a colon in it from being taken for a protocol.
  const std::string url = "file:" + file_->temporary_path();
  const AVCodec* codec = avcodec_find_encoder_by_name(spec.encoder.c_str());
  if (!codec) fail("this libavcodec has no " + spec.encoder + " encoder");

  AVFormatContext* output = nullptr;
  check(avformat_alloc_output_context2(&output, nullptr, spec.muxer.c_str(), url.c_str()),
        "cannot set up the " + spec.muxer + " muxer");
  output_.reset(output);

  codec_.reset(avcodec_alloc_context3(codec));
  if (!codec_) fail("cannot allocate the encoder");
  AVCodecContext& c = *codec_;
  c.width = width;
  c.height = height;
  c.time_base = AVRational{1, fps};
  c.framerate = AVRational{fps, 1};
  c.sample_aspect_ratio = AVRational{1, 1};
  c.pix_fmt = spec.pix_fmt;
  if (spec.bit_rate >= 0) c.bit_rate = spec.bit_rate;
  c.thread_count = spec.threads;
  if (spec.bt709_tags) {
    c.color_primaries = AVCOL_PRI_BT709;
    c.color_trc = AVCOL_TRC_BT709;
    c.colorspace = AVCOL_SPC_BT709;
    c.color_range = AVCOL_RANGE_MPEG;
  }
  // MP4 and WebM keep the codec's headers in the container, not the stream.
  if (output_->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  for (const auto& [key, value] : spec.codec_options)
    check(av_opt_set(c.priv_data, key.c_str(), value.c_str(), 0),
          "cannot set " + spec.encoder + "'s " + key + " to " + value);
  check(avcodec_open2(&c, codec, nullptr), "cannot open the " + spec.encoder + " encoder");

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

  // Opened last so that a codec that cannot start never creates a file.
  if (int err = avio_open(&output_->pb, url.c_str(), AVIO_FLAG_WRITE); err < 0) {
    throw BadInput(file_->path() + ": cannot create the file: " + av::error_text(err));
  }
  AVDictionary* options = nullptr;
  for (const auto& [key, value] : spec.muxer_options)
    av_dict_set(&options, key.c_str(), value.c_str(), 0);
  const int err = avformat_write_header(output_.get(), &options);
  av_dict_free(&options);
  check(err, "cannot write the " + spec.muxer + " header");
}

AVFrame& LibavEncoder::picture() {
  if (finished_) fail("a frame came after finish()");
  check(av_frame_make_writable(frame_.get()), "cannot reuse the frame buffer");
  return *frame_;
}

void LibavEncoder::send_picture() {
  frame_->pts = next_pts_++;
  encode(frame_.get());
}

void LibavEncoder::finish() {
  if (finished_) return;
  encode(nullptr);  // drains the frames the encoder holds (lookahead, B-frames, WebP's whole file)
  check(av_write_trailer(output_.get()), "cannot finish the file");
  check(avio_closep(&output_->pb), "cannot close the file");
  file_->commit();
  finished_ = true;
}

void LibavEncoder::check_frame(const Image& frame) const {
  const AVCodecContext& c = *codec_;
  if (frame.width != c.width || frame.height != c.height) {
    fail("a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
         " came for a video of " + std::to_string(c.width) + "x" + std::to_string(c.height));
  }
  if (frame.stride < 4 * frame.width ||
      frame.pixels.size() < static_cast<std::size_t>(frame.stride) * frame.height) {
    fail("a frame's rows do not fit in its pixel buffer");
  }
}

void LibavEncoder::fail(const std::string& what) const {
  throw RenderFailure(file_->path() + ": " + what);
}

void LibavEncoder::check(int code, const std::string& what) const {
  if (code < 0) fail(what + ": " + av::error_text(code));
}

void LibavEncoder::encode(const AVFrame* frame) {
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

}  // namespace micro3d::render
