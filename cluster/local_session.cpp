// The session of a build without MPI: one process, no workers.
#include "cluster/session.hpp"

namespace micro3d::cluster {

struct Session::State {};

Session::Session(int, char**) {}
Session::~Session() = default;
bool Session::worker() const {
  return false;
}
int Session::serve() {
  return 0;
}
ClusterBackend* Session::backend() const {
  return nullptr;
}
int Session::finish(int code) {
  return code;
}

}  // namespace micro3d::cluster
