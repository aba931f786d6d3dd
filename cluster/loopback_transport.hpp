#pragma once
// Transports between threads of one process: rank r's endpoint of a
// LoopbackNetwork of N ranks. The protocol (dispatcher, worker loop) runs
// over it unchanged, so tests and benchmarks exercise it without mpirun, and
// the cost of MPI itself can be told apart from the protocol's.
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "cluster/transport.hpp"

namespace micro3d::cluster {

class LoopbackNetwork {
 public:
  explicit LoopbackNetwork(int ranks) : boxes_(ranks) {
    for (auto& b : boxes_) b = std::make_unique<Box>();
  }
  int size() const { return static_cast<int>(boxes_.size()); }

  class Endpoint : public Transport {
   public:
    Endpoint(LoopbackNetwork& net, int rank) : net_(net), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return net_.size(); }
    void send(int to, Tag tag, std::vector<char> bytes) override {
      Box& box = *net_.boxes_.at(to);
      {
        std::lock_guard lock(box.mutex);
        box.messages.push_back({rank_, tag, std::move(bytes)});
      }
      box.ready.notify_one();
    }
    std::optional<Message> receive(std::chrono::microseconds wait) override {
      Box& box = *net_.boxes_.at(rank_);
      std::unique_lock lock(box.mutex);
      box.ready.wait_for(lock, wait, [&] { return !box.messages.empty(); });
      if (box.messages.empty()) return std::nullopt;
      Message m = std::move(box.messages.front());
      box.messages.pop_front();
      return m;
    }
    void flush() override {}

   private:
    LoopbackNetwork& net_;
    int rank_;
  };

 private:
  struct Box {
    std::mutex mutex;
    std::condition_variable ready;
    std::deque<Message> messages;
  };
  std::vector<std::unique_ptr<Box>> boxes_;
};

}  // namespace micro3d::cluster
