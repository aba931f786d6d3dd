// GIF through FFmpeg's own palette filters (libavfilter), as the FFmpeg
// ecosystem makes GIFs: palettegen sees every frame as it comes and gives
// the clip's one palette at the end (255 colours and a transparent entry),
// then paletteuse maps each frame onto it with the style's dither (none by
// default: docs/PERFORMANCE.md, "GIF", measured it against the others and
// against the median cut micro3d had by hand before). The frames wait in an
// unnamed temporary file (std::tmpfile, BGRA; gone with the process however
// it ends) in between, as `ffmpeg -vf palettegen` then `paletteuse` read a
// clip twice. libavcodec's GIF encoder then uses the transparent entry for
// the pixels a frame leaves as they were, and crops each frame to what
// changed.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavutil/opt.h>
}

#include "render/frame_sink.hpp"
#include "render/libav_encoder.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

struct FileClose {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
struct GraphFree {
  void operator()(AVFilterGraph* g) const { avfilter_graph_free(&g); }
};
using Graph = std::unique_ptr<AVFilterGraph, GraphFree>;

// A graph of buffer sources into one filter (its inputs in order) into a
// buffer sink: palettegen with one input, paletteuse with the frames and
// the palette.
class FilterChain {
 public:
  struct Source {
    int width, height;
    AVPixelFormat format;
  };
  FilterChain(const LibavEncoder& e, const std::string& filter, const std::string& options,
              const std::vector<Source>& sources, int fps)
      : e_(e), graph_(avfilter_graph_alloc()) {
    if (!graph_) e_.fail("cannot allocate a filter graph");
    graph_->nb_threads = 1;  // the same output on any machine; the sink has a thread of its own
    AVFilterContext* f = nullptr;
    e_.check(avfilter_graph_create_filter(&f, avfilter_get_by_name(filter.c_str()), filter.c_str(),
                                          options.c_str(), nullptr, graph_.get()),
             "cannot set up libavfilter's " + filter + " with " + options);
    for (std::size_t k = 0; k < sources.size(); ++k) {
      char args[160];
      std::snprintf(args, sizeof args,
                    "video_size=%dx%d:pix_fmt=%d:time_base=1/%d:pixel_aspect=1/1", sources[k].width,
                    sources[k].height, static_cast<int>(sources[k].format), fps);
      AVFilterContext* src = nullptr;
      const std::string name = "in" + std::to_string(k);
      e_.check(avfilter_graph_create_filter(&src, avfilter_get_by_name("buffer"), name.c_str(),
                                            args, nullptr, graph_.get()),
               "cannot set up a buffer source");
      e_.check(avfilter_link(src, 0, f, static_cast<unsigned>(k)), "cannot link " + filter);
      sources_.push_back(src);
    }
    e_.check(avfilter_graph_create_filter(&sink_, avfilter_get_by_name("buffersink"), "out",
                                          nullptr, nullptr, graph_.get()),
             "cannot set up a buffer sink");
    e_.check(avfilter_link(f, 0, sink_, 0), "cannot link " + filter);
    e_.check(avfilter_graph_config(graph_.get(), nullptr), "cannot configure " + filter);
  }
  // `frame` into input k (nullptr: its end); the graph keeps its own reference.
  void push(int k, AVFrame* frame) {
    e_.check(av_buffersrc_add_frame_flags(sources_[k], frame, AV_BUFFERSRC_FLAG_KEEP_REF),
             "libavfilter refused a frame");
  }
  // The next output frame into `out`: false when none is ready yet or the
  // stream has ended.
  bool pull(AVFrame* out) {
    const int r = av_buffersink_get_frame(sink_, out);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return false;
    e_.check(r, "libavfilter failed");
    return true;
  }

 private:
  const LibavEncoder& e_;
  Graph graph_;
  std::vector<AVFilterContext*> sources_;
  AVFilterContext* sink_ = nullptr;
};

// palettegen's defaults, spelled out: 256 entries of which one is
// transparent, statistics over every frame (one palette for the clip).
constexpr const char* kPalettegen = "max_colors=256:reserve_transparent=1:stats_mode=full";

class GifSink final : public FrameSink {
 public:
  GifSink(const std::string& path, const VideoSettings& settings)
      : settings_(settings),
        encoder_(path, settings.width, settings.height, settings.fps,
                 {"gif", "gif", ".gif", AV_PIX_FMT_PAL8, false, {}, {{"loop", "0"}}}),
        frames_file_(std::tmpfile()),
        palettegen_(encoder_, "palettegen", kPalettegen,
                    {{settings.width, settings.height, AV_PIX_FMT_BGRA}}, settings.fps),
        frame_(av_frame_alloc()),
        out_(av_frame_alloc()) {
    if (!frames_file_) encoder_.fail("cannot create a temporary file for the frames");
    if (!frame_ || !out_) encoder_.fail("cannot allocate a frame");
    frame_->width = settings.width, frame_->height = settings.height;
    frame_->format = AV_PIX_FMT_BGRA;
    encoder_.check(av_frame_get_buffer(frame_.get(), 0), "cannot allocate a frame");
  }

  void consume(const Image& frame) override {
    encoder_.check_frame(frame);
    encoder_.check(av_frame_make_writable(frame_.get()), "cannot write a frame");
    const std::size_t row = static_cast<std::size_t>(4) * frame.width;
    for (int y = 0; y < frame.height; ++y) {
      std::memcpy(frame_->data[0] + y * frame_->linesize[0], frame.row(y), row);
      if (std::fwrite(frame.row(y), 1, row, frames_file_.get()) != row)
        encoder_.fail("cannot keep a frame in the temporary file (disk full?)");
    }
    frame_->pts = frames_++;
    palettegen_.push(0, frame_.get());
    // palettegen gives nothing before the end; nothing to pull.
  }

  void finish() override {
    if (frames_ > 0) {
      palettegen_.push(0, nullptr);
      av::Frame palette(av_frame_alloc());
      if (!palette || !palettegen_.pull(palette.get())) encoder_.fail("palettegen gave no palette");
      FilterChain paletteuse(
          encoder_, "paletteuse", "dither=" + settings_.gif_dither,
          {{settings_.width, settings_.height, AV_PIX_FMT_BGRA},
           {palette->width, palette->height, static_cast<AVPixelFormat>(palette->format)}},
          settings_.fps);
      palette->pts = 0;
      paletteuse.push(1, palette.get());
      paletteuse.push(1, nullptr);  // one palette: paletteuse keeps it for every frame
      if (std::fflush(frames_file_.get()) != 0 || std::fseek(frames_file_.get(), 0, SEEK_SET) != 0)
        encoder_.fail("cannot read the frames back from the temporary file");
      const std::size_t row = static_cast<std::size_t>(4) * settings_.width;
      for (long f = 0; f < frames_; ++f) {
        encoder_.check(av_frame_make_writable(frame_.get()), "cannot write a frame");
        for (int y = 0; y < settings_.height; ++y)
          if (std::fread(frame_->data[0] + y * frame_->linesize[0], 1, row, frames_file_.get()) !=
              row)
            encoder_.fail("cannot read the frames back from the temporary file");
        frame_->pts = f;
        paletteuse.push(0, frame_.get());
        drain(paletteuse);
      }
      paletteuse.push(0, nullptr);
      drain(paletteuse);
      if (sent_ != frames_) encoder_.fail("paletteuse gave " + std::to_string(sent_) + " frames");
    }
    encoder_.finish();
    frames_file_.reset();
  }

 private:
  // Every frame paletteuse has ready, to the encoder: PAL8 rows and palette.
  void drain(FilterChain& paletteuse) {
    while (paletteuse.pull(out_.get())) {
      AVFrame& picture = encoder_.picture();
      for (int y = 0; y < settings_.height; ++y)
        std::memcpy(picture.data[0] + y * picture.linesize[0],
                    out_->data[0] + y * out_->linesize[0], settings_.width);
      std::memcpy(picture.data[1], out_->data[1], 256 * 4);
      av_frame_unref(out_.get());
      encoder_.send_picture();
      ++sent_;
    }
  }

  VideoSettings settings_;
  LibavEncoder encoder_;
  std::unique_ptr<std::FILE, FileClose> frames_file_;
  FilterChain palettegen_;
  av::Frame frame_, out_;
  long frames_ = 0, sent_ = 0;
};

}  // namespace

std::unique_ptr<FrameSink> make_gif_sink(const std::string& path, const VideoSettings& settings) {
  return std::make_unique<GifSink>(path, settings);
}

const std::vector<std::string>& gif_dithers() {
  // paletteuse's dither option (libavfilter/vf_paletteuse.c).
  static const std::vector<std::string> dithers{
      "none", "bayer", "heckbert", "floyd_steinberg", "sierra2", "sierra2_4a"};
  return dithers;
}

}  // namespace micro3d::render
