#include "render/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace micro3d::render {

Progress::Progress(std::string what, int total, bool enabled)
    : what_(std::move(what)),
      total_(total),
      enabled_(enabled && ::isatty(2)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(int done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double fps = seconds > 0 ? done / seconds : 0;
  const double left = fps > 0 ? (total_ - done) / fps : 0;
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
  std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d frames  %.0f fps  %.0f s left ", what_.c_str(), filled,
               "##############################", kWidth - filled, "", done, total_, fps, left);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  update(total_);
  std::fprintf(stderr, "\n");
}

}  // namespace micro3d::render
