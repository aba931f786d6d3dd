#pragma once
// How many tasks (skirmishes) rank 0 sends a worker, and when. A worker
// returns each task's result as soon as it is done (results of tasks that
// finish together travel in one message), and rank 0 keeps every worker
// holding tasks_in_flight(T) unfinished tasks for its T threads: one per
// thread and a quarter more queued, so no thread waits for a round trip,
// and little is queued on one worker when the batch runs out (the
// generation barrier: docs/PERFORMANCE.md, "Cluster"). Packet sizes follow
// guided self-scheduling weighted by threads: with R tasks not yet handed
// out and C threads on all workers, at least ceil(R T / (2 C)) (large
// packets while much remains, so rank 0 sends few messages), and at least
// what tops the worker up. A fixed size (MICRO3D_MPI_PACKET, for tests and
// measurements) replaces the rule; results never depend on either.
#include <algorithm>
#include <cstdint>

namespace micro3d::cluster {

inline constexpr int kMaxPacket = 4096;

inline int tasks_in_flight(int worker_threads) {
  const int t = std::max(1, worker_threads);
  return t + std::max(1, (t + 3) / 4);
}

// The next packet's size for a worker of `worker_threads` threads holding
// `held` unfinished tasks; 0 when it needs none (or nothing remains).
inline int packet_size(std::int64_t remaining, int worker_threads, int total_threads, int held,
                       int fixed_size) {
  const int want = tasks_in_flight(worker_threads);
  if (remaining <= 0 || held >= want) return 0;
  if (fixed_size > 0) return static_cast<int>(std::min<std::int64_t>(fixed_size, remaining));
  const std::int64_t share = 2 * static_cast<std::int64_t>(std::max(1, total_threads));
  const std::int64_t guided = (remaining * std::max(1, worker_threads) + share - 1) / share;
  const std::int64_t p = std::max<std::int64_t>(guided, want - held);
  return static_cast<int>(
      std::clamp<std::int64_t>(p, 1, std::min<std::int64_t>(kMaxPacket, remaining)));
}

}  // namespace micro3d::cluster
