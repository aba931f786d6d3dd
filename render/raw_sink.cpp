// Raw RGBA frames on a stream, for piping into another program.
#include <signal.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "render/frame_sink.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

class RawSink final : public FrameSink {
 public:
  explicit RawSink(std::FILE* stream)
      : stream_(stream), name_(stream == stdout ? "standard output" : "raw output stream") {}

  void consume(const Image& frame) override {
    if (frame.stride < 4 * frame.width ||
        frame.pixels.size() < static_cast<std::size_t>(frame.stride) * frame.height) {
      throw RenderFailure(name_ + ": a frame's rows do not fit in its pixel buffer");
    }
    const std::size_t row_bytes = static_cast<std::size_t>(4) * frame.width;
    buffer_.resize(row_bytes * frame.height);  // no allocation once the size is known
    std::uint8_t* out = buffer_.data();
    for (int y = 0; y < frame.height; ++y) {
      const std::uint8_t* in = frame.row(y);
      for (int x = 0; x < frame.width; ++x, in += 4, out += 4) {
        out[0] = in[2];
        out[1] = in[1];
        out[2] = in[0];
        out[3] = in[3];
      }
    }
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), stream_) != buffer_.size()) fail();
    // A reader at the other end of a pipe gets whole frames as they are made.
    if (std::fflush(stream_) != 0) fail();
  }

  void finish() override {
    if (std::fflush(stream_) != 0) fail();
  }

 private:
  [[noreturn]] void fail() const {
    throw RenderFailure(name_ + ": cannot write a frame: " + std::strerror(errno));
  }

  std::FILE* stream_;
  std::string name_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<FrameSink> make_raw_sink(std::FILE* stream) {
  // A reader that quits early (ffmpeg ... | head) would otherwise kill the
  // process with SIGPIPE, silently; ignored, the write fails with EPIPE and
  // becomes a RenderFailure with a message. A handler someone installed stays.
  struct sigaction current {};
  if (sigaction(SIGPIPE, nullptr, &current) == 0 && current.sa_handler == SIG_DFL) {
    signal(SIGPIPE, SIG_IGN);
  }
  return std::make_unique<RawSink>(stream);
}

}  // namespace micro3d::render
