#pragma once
// SIGINT for long runs (evolve, coevolve): while a guard lives, a first
// Ctrl-C only asks the run to stop after the work in progress has been
// written; a second ends the process at once (the last checkpoint holds).
//
// Under mpirun a Ctrl-C reaches rank 0 as SIGTERM, and mpirun kills the job
// a second later: the MPI session (cluster/session.hpp) asks for a stop
// with request_stop(), and evaluations that cannot finish in time give up
// with EvaluationInterrupted, which the run drivers treat as a stop before
// the generation in progress (whose files were never written).
#include <stdexcept>

namespace micro3d {

// What a Ctrl-C does to every guard; safe in a signal handler.
void request_stop() noexcept;
// Whether a stop was asked for (a Ctrl-C under a guard, or request_stop()).
bool stop_pending() noexcept;

class EvaluationInterrupted : public std::runtime_error {
 public:
  EvaluationInterrupted() : std::runtime_error("interrupted") {}
};

// A run stopped by Ctrl-C at a consistent checkpoint, seen by a caller that
// cannot return the run driver's RunResult (an experiment's stage): the
// command exits 130 with this message, as `evolve` does.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
