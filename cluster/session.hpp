#pragma once
// The process's part in an MPI job, made first thing in main. Launched by
// mpirun or srun (their environment says so) with several ranks, rank 0
// installs the cluster back-end (cluster/cluster_backend.hpp) and runs the
// command as usual, and every other rank becomes a worker (cluster/
// worker.hpp) whatever its command line says, apart from --threads.
// Launched any other way, or built without MPI (cluster/local_session.cpp),
// nothing changes: no MPI call is made.
//
// Under mpirun a Ctrl-C reaches every rank as SIGTERM, and so does the end
// of a job one of whose ranks died; rank 0 turns it into a stop request
// (rundir/interrupt.hpp), the command ends at its last consistent
// checkpoint, and finish() names a worker of this host that is gone.
#include <memory>

namespace micro3d::cluster {

class ClusterBackend;

class Session {
 public:
  Session(int argc, char** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  bool worker() const;
  // A worker's whole life; its exit code.
  int serve();
  // Rank 0 after the command: stops the workers and returns `code`, or
  // after a stop request says why and leaves at once (mpirun is killing
  // the job; waiting for ranks that may be gone would only hang).
  int finish(int code);
  // Rank 0's back-end when there are workers, else nullptr (benchmarks).
  ClusterBackend* backend() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace micro3d::cluster
