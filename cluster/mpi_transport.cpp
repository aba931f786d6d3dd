#include "cluster/mpi_transport.hpp"

#include <mpi.h>

#include <stdexcept>
#include <thread>

namespace micro3d::cluster {

struct MpiTransport::Pending {
  std::vector<char> bytes;
  MPI_Request request = MPI_REQUEST_NULL;
};

MpiTransport::MpiTransport() {
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiTransport::~MpiTransport() = default;

void MpiTransport::send(int to, Tag tag, std::vector<char> bytes) {
  auto p = std::make_unique<Pending>();
  p->bytes = std::move(bytes);
  if (p->bytes.size() > static_cast<std::size_t>(INT32_MAX))
    throw std::runtime_error("cluster: message over 2 GB");
  MPI_Isend(p->bytes.data(), static_cast<int>(p->bytes.size()), MPI_BYTE, to, static_cast<int>(tag),
            MPI_COMM_WORLD, &p->request);
  pending_.push_back(std::move(p));
  reap(false);
}

void MpiTransport::reap(bool wait) {
  while (!pending_.empty()) {
    int done = 0;
    if (wait)
      MPI_Wait(&pending_.front()->request, MPI_STATUS_IGNORE), done = 1;
    else
      MPI_Test(&pending_.front()->request, &done, MPI_STATUS_IGNORE);
    if (!done) return;
    pending_.pop_front();
  }
}

std::optional<Message> MpiTransport::receive(std::chrono::microseconds wait) {
  const auto until = std::chrono::steady_clock::now() + wait;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      int count = 0;
      MPI_Get_count(&status, MPI_BYTE, &count);
      Message m;
      m.rank = status.MPI_SOURCE;
      m.tag = static_cast<Tag>(status.MPI_TAG);
      m.bytes.resize(count);
      MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      return m;
    }
    reap(false);
    if (std::chrono::steady_clock::now() >= until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

void MpiTransport::flush() {
  reap(true);
}

}  // namespace micro3d::cluster
