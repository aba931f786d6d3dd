// The session of a build with MPI (cluster/session.hpp).
#include <mpi.h>
#include <csignal>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cluster/cluster_backend.hpp"
#include "cluster/mpi_transport.hpp"
#include "cluster/session.hpp"
#include "cluster/worker.hpp"
#include "rundir/interrupt.hpp"

namespace micro3d::cluster {
namespace {

// mpirun (Open MPI), srun (PMI-2 or PMIx) and MPICH's hydra set these.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (const char* e = std::getenv(v); e && *e) return true;
  return false;
}

extern "C" void on_terminate(int) {
  request_stop();
}

}  // namespace

struct Session::State {
  bool mpi = false;
  int threads = 1;
  std::unique_ptr<MpiTransport> transport;
  std::unique_ptr<Dispatcher> dispatcher;
  std::unique_ptr<ClusterBackend> backend;
};

Session::Session(int argc, char** argv) : state_(std::make_unique<State>()) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  state_->mpi = true;
  state_->transport = std::make_unique<MpiTransport>();
  if (state_->transport->rank() != 0) {
    // A worker stops when rank 0 says so, or when mpirun kills the job.
    std::signal(SIGINT, SIG_IGN);
    state_->threads = worker_threads(argc, argv);
    return;
  }
  std::signal(SIGTERM, on_terminate);
  if (state_->transport->size() > 1) {
    try {
      state_->dispatcher = std::make_unique<Dispatcher>(*state_->transport);
    } catch (const EvaluationInterrupted&) {
      std::_Exit(130);  // stopped before the workers even said hello
    }
    state_->backend = std::make_unique<ClusterBackend>(*state_->dispatcher);
    set_evaluation_backend(state_->backend.get());
  }
}

Session::~Session() {
  if (!state_->mpi) return;
  set_evaluation_backend(nullptr);
  state_->backend.reset();
  state_->dispatcher.reset();
  state_->transport.reset();
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

bool Session::worker() const {
  return state_->mpi && state_->transport->rank() != 0;
}

int Session::serve() {
  return cluster::serve(*state_->transport, state_->threads);
}

ClusterBackend* Session::backend() const {
  return state_->backend.get();
}

int Session::finish(int code) {
  if (!state_->dispatcher) return code;
  if (stop_pending()) {
    const std::vector<WorkerInfo> gone = state_->dispatcher->vanished_local_workers();
    for (const WorkerInfo& w : gone)
      std::fprintf(stderr,
                   "micro3d: worker rank %d (pid %llu on %s) died; mpirun is ending the job\n",
                   w.rank, static_cast<unsigned long long>(w.pid), w.host.c_str());
    if (gone.empty())
      std::fprintf(stderr,
                   "micro3d: mpirun is ending the job (Ctrl-C, a cancelled job, or a rank on "
                   "another node that died: see mpirun's message)\n");
    std::fflush(nullptr);
    std::_Exit(code);
  }
  state_->dispatcher->stop_workers();
  return code;
}

}  // namespace micro3d::cluster
