#pragma once
// Writes a generation's files on a thread of its own while the next
// generation is evaluated. On a cluster, the generation's skirmishes take
// tens of milliseconds on hundreds of cores, and four fsync'ed files on a
// network file system as long: written in line, they would leave every
// worker idle (docs/PERFORMANCE.md, "Cluster"). One job at a time, in
// order: a job starts only after the previous one ended, so a run killed at
// any moment has each file whole (base/atomic_file.hpp) and a checkpoint no
// newer than the data files it follows.
#include <exception>
#include <functional>
#include <thread>

namespace micro3d {

class BackgroundWriter {
 public:
  BackgroundWriter() = default;
  ~BackgroundWriter();  // waits (errors then are lost: call wait() first)
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  // Waits for the previous job (rethrowing its error), then starts `job`.
  void submit(std::function<void()> job);
  // Waits for the job in progress; rethrows what it threw.
  void wait();

 private:
  std::thread thread_;
  std::exception_ptr error_;
};

}  // namespace micro3d
