#pragma once
// A worker rank's whole life (ranks 1..N-1 under mpirun): say hello with its
// thread count, then rebuild each recipe rank 0 defines (cluster/
// micro_recipe.hpp) and play the packets it sends on `threads` threads,
// returning each task's objectives as soon as it is done (those finished
// together in one message), until kStop. Tasks of the packets it holds
// share one pool, so no thread waits for the rest of a packet. A worker reads no file and
// writes none: everything it knows came in a message.
#include "cluster/transport.hpp"

namespace micro3d::cluster {

// Returns the process's exit code (0 after kStop; 1 after reporting an
// error to rank 0 and on stderr).
int serve(Transport& transport, int threads);

// The thread count of a worker: its command line's --threads N (or
// --threads=N), the same option rank 0 parses, else the hardware threads of
// its node divided among the ranks mpirun placed there.
int worker_threads(int argc, char** argv);

}  // namespace micro3d::cluster
