#pragma once
// SIGINT for long runs (evolve, coevolve): while a guard lives, a first
// Ctrl-C only asks the run to stop after the work in progress has been
// written; a second ends the process at once (the last checkpoint holds).
namespace micro3d {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Whether a Ctrl-C arrived since the guard was made.
  bool stop_requested() const;

 private:
  void (*previous_)(int) = nullptr;
};

}  // namespace micro3d
