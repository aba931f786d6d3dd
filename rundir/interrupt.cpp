#include "rundir/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace micro3d {
namespace {

std::atomic<bool> stop_flag{false};

extern "C" void on_interrupt(int) {
  stop_flag = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

}  // namespace

void request_stop() noexcept {
  stop_flag = true;
}

bool stop_pending() noexcept {
  return stop_flag;
}

InterruptGuard::InterruptGuard() {
  stop_flag = false;
  previous_ = std::signal(SIGINT, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_);
}

bool InterruptGuard::stop_requested() const {
  return stop_flag;
}

}  // namespace micro3d
