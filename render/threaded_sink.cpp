// A sink on a thread of its own, so that rendering overlaps encoding.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "render/frame_sink.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

// A ring of `depth` frames. The producer fills slot write_, the worker drains
// slot read_; queued_ (under the mutex) counts the slots filled and not yet
// consumed, so each side touches a slot the other cannot, without holding the
// lock while copying or encoding. The slots keep their buffers, so once each
// has held one frame nothing is allocated per frame.
class ThreadedSink final : public FrameSink {
 public:
  ThreadedSink(std::unique_ptr<FrameSink> inner, int depth)
      : inner_(std::move(inner)), slots_(static_cast<std::size_t>(std::max(1, depth))) {
    worker_ = std::thread([this] { run(); });
  }
  ThreadedSink(const ThreadedSink&) = delete;
  ThreadedSink& operator=(const ThreadedSink&) = delete;

  // Without finish(): the frames still queued are dropped, and inner_ goes
  // with this object, removing whatever it had written.
  ~ThreadedSink() override {
    {
      std::lock_guard lock(mutex_);
      abandoned_ = true;
    }
    frame_ready_.notify_one();
    if (worker_.joinable()) worker_.join();
  }

  void consume(const Image& frame) override {
    {
      std::unique_lock lock(mutex_);
      if (closing_) throw RenderFailure("encoding thread: a frame came after finish()");
      // The error wakes us too: a worker that died never frees a slot.
      slot_free_.wait(lock, [&] { return queued_ < slots_.size() || error_; });
      if (error_) std::rethrow_exception(error_);
    }
    Image& slot = slots_[write_];
    slot.width = frame.width;
    slot.height = frame.height;
    slot.stride = frame.stride;
    slot.pixels.assign(frame.pixels.begin(), frame.pixels.end());  // reuses the capacity
    write_ = (write_ + 1) % slots_.size();
    {
      std::lock_guard lock(mutex_);
      ++queued_;
    }
    frame_ready_.notify_one();
  }

  void finish() override {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    frame_ready_.notify_one();
    if (worker_.joinable()) worker_.join();
    if (error_) std::rethrow_exception(error_);
    if (!inner_finished_) {
      inner_->finish();
      inner_finished_ = true;
    }
  }

 private:
  void run() {
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        frame_ready_.wait(lock, [&] { return queued_ > 0 || closing_ || abandoned_; });
        if (abandoned_ || queued_ == 0) return;
      }
      try {
        inner_->consume(slots_[read_]);
      } catch (...) {
        {
          std::lock_guard lock(mutex_);
          error_ = std::current_exception();
        }
        slot_free_.notify_one();
        return;
      }
      read_ = (read_ + 1) % slots_.size();
      {
        std::lock_guard lock(mutex_);
        --queued_;
      }
      slot_free_.notify_one();
    }
  }

  std::unique_ptr<FrameSink> inner_;
  std::vector<Image> slots_;
  std::size_t write_ = 0;  // the producer's alone
  std::size_t read_ = 0;   // the worker's alone
  bool inner_finished_ = false;

  std::mutex mutex_;
  std::condition_variable frame_ready_;
  std::condition_variable slot_free_;
  std::size_t queued_ = 0;
  bool closing_ = false;
  bool abandoned_ = false;
  std::exception_ptr error_;

  std::thread worker_;  // last: started once everything it uses exists
};

}  // namespace

std::unique_ptr<FrameSink> make_threaded_sink(std::unique_ptr<FrameSink> inner, int depth) {
  return std::make_unique<ThreadedSink>(std::move(inner), depth);
}

}  // namespace micro3d::render
