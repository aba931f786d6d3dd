#pragma once
// The Transport over MPI_COMM_WORLD: MPI_Isend of byte buffers kept until
// they complete (so two ranks sending large messages to each other never
// deadlock in rendezvous), MPI_Iprobe and MPI_Recv to receive, short sleeps
// while idle (Open MPI's blocking calls spin, which would take a core from
// a worker on rank 0's node). Only the thread that made it may call it
// (MPI_THREAD_FUNNELED). The one file of the cluster library that includes
// mpi.h, with mpi_session.cpp.
#include <deque>
#include <memory>

#include "cluster/transport.hpp"

namespace micro3d::cluster {

class MpiTransport : public Transport {
 public:
  MpiTransport();
  ~MpiTransport() override;
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int to, Tag tag, std::vector<char> bytes) override;
  std::optional<Message> receive(std::chrono::microseconds wait) override;
  void flush() override;

 private:
  struct Pending;
  void reap(bool wait);
  int rank_ = 0, size_ = 1;
  std::deque<std::unique_ptr<Pending>> pending_;
};

}  // namespace micro3d::cluster
