// PNG output through cairo: a folder of numbered frames, or one still.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <cairo.h>

#include "render/frame_sink.hpp"
#include "render/output_target.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

namespace fs = std::filesystem;

// Writes `frame` as a PNG at file.temporary_path(); the caller commits it.
void write_png(const Image& frame, const AtomicFile& file) {
  // cairo reads the rows through a bare pointer.
  if (frame.stride < 4 * frame.width ||
      frame.pixels.size() < static_cast<std::size_t>(frame.stride) * frame.height) {
    throw RenderFailure(file.path() + ": a frame's rows do not fit in its pixel buffer");
  }
  // Our BGRA bytes are cairo's ARGB32 on little-endian machines, and opaque
  // pixels are the same premultiplied or not, so cairo reads the frame in place.
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      const_cast<unsigned char*>(frame.pixels.data()), CAIRO_FORMAT_ARGB32, frame.width,
      frame.height, frame.stride);
  cairo_status_t status = cairo_surface_status(surface);
  if (status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_write_to_png(surface, file.temporary_path().c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw RenderFailure(file.path() + ": cannot write the PNG: " + cairo_status_to_string(status));
  }
}

class PngFramesSink final : public FrameSink {
 public:
  explicit PngFramesSink(const std::string& dir) : dir_(dir) {
    std::error_code error;
    created_dir_ = fs::create_directories(dir_, error);
    if (error) throw BadInput(dir + ": cannot create the folder: " + error.message());
    // Checked now so that an unwritable folder is a usage error, not a failure
    // halfway through the render.
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
      throw BadInput(dir + ": cannot write in the folder: " + std::strerror(errno));
    }
  }
  PngFramesSink(const PngFramesSink&) = delete;
  PngFramesSink& operator=(const PngFramesSink&) = delete;

  ~PngFramesSink() override {
    if (finished_) return;
    std::error_code ignored;
    for (const fs::path& p : written_) fs::remove(p, ignored);
    if (created_dir_) fs::remove(dir_, ignored);  // only if empty: never someone else's files
  }

  void consume(const Image& frame) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05zu.png", written_.size());
    const fs::path path = dir_ / name;
    const auto file = create_output(path.string(), ".png");
    write_png(frame, *file);
    file->commit();
    written_.push_back(path);
  }

  void finish() override { finished_ = true; }

 private:
  fs::path dir_;
  bool created_dir_ = false;
  std::vector<fs::path> written_;
  bool finished_ = false;
};

class PngStillSink final : public FrameSink {
 public:
  // Creating the temporary now turns an unwritable path into a usage error
  // before any rendering is spent on it.
  explicit PngStillSink(const std::string& path) : file_(create_output(path, ".png")) {}

  void consume(const Image& frame) override {
    if (written_) return;
    write_png(frame, *file_);
    written_ = true;
  }

  void finish() override {
    if (finished_) return;
    if (!written_) throw RenderFailure(file_->path() + ": no frame came to make the still");
    file_->commit();
    finished_ = true;
  }

 private:
  std::unique_ptr<AtomicFile> file_;
  bool written_ = false;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<FrameSink> make_png_frames_sink(const std::string& dir) {
  return std::make_unique<PngFramesSink>(dir);
}

std::unique_ptr<FrameSink> make_png_still_sink(const std::string& path) {
  return std::make_unique<PngStillSink>(path);
}

}  // namespace micro3d::render
