#pragma once
// One encoder and one muxer writing one file, after FFmpeg's
// doc/examples/mux.c and encode_video.c: the stream's state in one object,
// the send-frame / receive-packet loop with its flush, every call checked.
// The video sinks (H.264/MP4, VP9/WebM, animated WebP, GIF) differ only in
// the EncoderSpec they open and in how they fill the picture. The file is
// written under a temporary name and renamed into place by finish(); an
// encoder destroyed before that removes it.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include <libavutil/pixfmt.h>
}

#include "base/atomic_file.hpp"
#include "render/image.hpp"
#include "render/libav_handles.hpp"

namespace micro3d::render {

struct EncoderSpec {
  std::string muxer;        // libavformat's short name: "mp4", "webm", "webp", "gif"
  std::string encoder;      // libavcodec's: "libx264", "libvpx-vp9", "libwebp_anim", "gif"
  std::string extension;    // kept by the temporary file, which libavformat goes by
  AVPixelFormat pix_fmt;    // what the encoder is fed
  bool bt709_tags = false;  // tag primaries, transfer and matrix BT.709, limited range
  // Private options of the encoder (av_opt_set on priv_data) and of the
  // muxer (avformat_write_header), in order.
  std::vector<std::pair<std::string, std::string>> codec_options, muxer_options;
  std::int64_t bit_rate = -1;  // AVCodecContext::bit_rate when >= 0 (0: VP9's constant quality)
  int threads = 1;             // AVCodecContext::thread_count: fixed, so the bytes are too
};

class LibavEncoder {
 public:
  // Throws BadInput if `path` cannot be created, RenderFailure if the codec
  // cannot be opened. Checks nothing about the size: the sinks do.
  LibavEncoder(const std::string& path, int width, int height, int fps, const EncoderSpec& spec);
  LibavEncoder(const LibavEncoder&) = delete;
  LibavEncoder& operator=(const LibavEncoder&) = delete;

  // The picture to fill for the next frame, writable (the encoder may still
  // reference the last one, which av_frame_make_writable copies away from).
  AVFrame& picture();
  // Encodes picture() as the next frame, at pts n (time base 1/fps).
  void send_picture();
  // Drains the encoder, writes the trailer, renames the file into place.
  void finish();

  const std::string& path() const { return file_->path(); }
  // Fails unless `frame` is the video's size and its rows fit its buffer
  // (the sinks read them through bare pointers).
  void check_frame(const Image& frame) const;
  [[noreturn]] void fail(const std::string& what) const;
  void check(int code, const std::string& what) const;

 private:
  void encode(const AVFrame* frame);  // nullptr: end of stream

  // Declared first so it outlives output_: the file is closed before removal.
  std::unique_ptr<AtomicFile> file_;
  av::Output output_;
  av::CodecContext codec_;
  AVStream* stream_ = nullptr;  // owned by output_
  av::Frame frame_;
  av::Packet packet_;
  std::int64_t next_pts_ = 0;
  bool finished_ = false;
};

}  // namespace micro3d::render
