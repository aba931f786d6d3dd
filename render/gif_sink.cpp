// GIF: the palette is the whole clip's (gif_palette.hpp), so frames wait in
// an unnamed temporary file (std::tmpfile: gone with the process, however it
// ends) as packed RGB until finish(), which makes the palette and then
// dithers and encodes each frame with libavcodec's GIF encoder. Entry 255 of
// the palette is transparent: libavcodec's encoder finds it
// (get_palette_transparency_index) and uses it for the pixels a frame leaves
// as they were, and crops each frame to the rectangle that changed.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
}

#include "render/frame_sink.hpp"
#include "render/gif_palette.hpp"
#include "render/libav_encoder.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

constexpr int kColours = 255;  // and one transparent entry
constexpr int kTransparentIndex = 255;

struct FileClose {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

class GifSink final : public FrameSink {
 public:
  GifSink(const std::string& path, const VideoSettings& settings)
      : settings_(settings),
        encoder_(path, settings.width, settings.height, settings.fps,
                 {"gif", "gif", ".gif", AV_PIX_FMT_PAL8, false, {}, {{"loop", "0"}}}),
        frames_file_(std::tmpfile()),
        rgb_(static_cast<std::size_t>(3) * settings.width * settings.height) {
    if (!frames_file_) encoder_.fail("cannot create a temporary file for the frames");
  }

  void consume(const Image& frame) override {
    encoder_.check_frame(frame);
    std::uint8_t* out = rgb_.data();
    for (int y = 0; y < frame.height; ++y) {
      const std::uint8_t* p = frame.row(y);
      for (int x = 0; x < frame.width; ++x, p += 4, out += 3) {
        out[0] = p[2], out[1] = p[1], out[2] = p[0];  // B G R A to R G B
      }
    }
    histogram_.add(rgb_.data(), rgb_.size() / 3);
    if (std::fwrite(rgb_.data(), 1, rgb_.size(), frames_file_.get()) != rgb_.size())
      encoder_.fail("cannot keep a frame in the temporary file (disk full?)");
    ++frames_;
  }

  void finish() override {
    if (frames_ > 0) {
      const std::vector<Rgb> palette = histogram_.median_cut(kColours);
      // libavcodec's PAL8: 256 native-endian 0xAARRGGBB words.
      std::uint32_t argb[256] = {};
      for (std::size_t k = 0; k < palette.size(); ++k)
        argb[k] = 0xFF000000u | palette[k][0] << 16 | palette[k][1] << 8 | palette[k][2];
      argb[kTransparentIndex] = 0;  // alpha 0: the transparent entry
      FrameDitherer ditherer(palette, settings_.width, settings_.height);
      if (std::fflush(frames_file_.get()) != 0 || std::fseek(frames_file_.get(), 0, SEEK_SET) != 0)
        encoder_.fail("cannot read the frames back from the temporary file");
      for (long f = 0; f < frames_; ++f) {
        if (std::fread(rgb_.data(), 1, rgb_.size(), frames_file_.get()) != rgb_.size())
          encoder_.fail("cannot read the frames back from the temporary file");
        AVFrame& picture = encoder_.picture();
        ditherer.dither(rgb_.data(), picture.data[0], picture.linesize[0]);
        std::memcpy(picture.data[1], argb, sizeof argb);
        encoder_.send_picture();
      }
    }
    encoder_.finish();
    frames_file_.reset();
  }

 private:
  VideoSettings settings_;
  LibavEncoder encoder_;
  std::unique_ptr<std::FILE, FileClose> frames_file_;
  std::vector<std::uint8_t> rgb_;  // one frame, packed R G B
  ColourHistogram histogram_;
  long frames_ = 0;
};

}  // namespace

std::unique_ptr<FrameSink> make_gif_sink(const std::string& path, const VideoSettings& settings) {
  return std::make_unique<GifSink>(path, settings);
}

}  // namespace micro3d::render
