#pragma once
// Rank 0's side of master/worker evaluation: knows the workers (their
// thread counts from their hellos), sends them recipes, and runs batches of
// tasks over them in packets (cluster/packet_plan.hpp), dynamically: a
// worker returns each result when its task is done and is topped up then,
// so fast and slow workers, and short and long skirmishes, balance
// themselves. Results land
// by task index, so neither the packet sizes, nor the order in which tasks
// are handed out, nor which worker plays a task, can change a bit of them.
//
// While it waits it checks stop_pending() (rundir/interrupt.hpp): under
// mpirun a Ctrl-C or a dead rank arrives as SIGTERM with a second to live,
// so it gives up with EvaluationInterrupted instead of finishing the batch.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "cluster/transport.hpp"
#include "cluster/wire.hpp"

namespace micro3d::cluster {

struct WorkerInfo {
  int rank = 0;
  int threads = 1;
  std::uint64_t pid = 0;
  std::string host;
};

// What one batch measured (for the benchmark and docs/PERFORMANCE.md).
struct BatchStats {
  int packets = 0;
  std::uint64_t bytes_sent = 0, bytes_received = 0;
  int result_messages = 0;
  // Rank 0's time from a result message's arrival to the worker's refill
  // sent (decoding, bookkeeping, encoding; not the receive itself).
  double handling_us = 0;
  std::vector<std::uint32_t> task_micros;  // task t's wall time on its worker, by t
};

class Dispatcher {
 public:
  // Waits for every worker's hello.
  explicit Dispatcher(Transport& transport);

  const std::vector<WorkerInfo>& workers() const { return workers_; }
  int total_threads() const { return total_threads_; }

  // Sends a recipe to every worker; returns its id.
  std::uint32_t define(RecipeKind kind, const std::vector<char>& recipe);
  void forget(std::uint32_t id);

  // Runs `tasks` tasks of recipe `id` in `generation`: write_task(t, out)
  // appends task t's bytes; task t's `doubles_per_task` results go to
  // out[t * doubles_per_task ...]. Tasks are handed out in `order` (a
  // permutation of 0..tasks-1; empty: 0, 1, ...). Throws
  // EvaluationInterrupted on a stop request and std::runtime_error naming
  // the rank when a worker reports an error.
  void run(std::uint32_t id, int generation, int tasks,
           const std::function<void(int, ByteWriter&)>& write_task, int doubles_per_task,
           std::span<double> out, std::span<const int> order = {}, BatchStats* stats = nullptr);

  // Tells every worker to stop (their loops end) and waits for delivery.
  void stop_workers();
  // Workers on this host whose process is gone (for the message when
  // mpirun stops the job).
  std::vector<WorkerInfo> vanished_local_workers() const;

 private:
  Transport& transport_;
  std::vector<WorkerInfo> workers_;
  int total_threads_ = 0;
  std::uint32_t next_recipe_ = 1;
  std::uint64_t next_packet_ = 1;
};

}  // namespace micro3d::cluster
