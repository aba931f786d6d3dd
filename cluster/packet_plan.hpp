#pragma once
// How many tasks (skirmishes) the next packet to a worker holds: guided
// self-scheduling weighted by the worker's threads. With R tasks not yet
// handed out, C threads on all workers and T on this one, a packet holds
// ceil(R T / (2 C)) tasks, at least 1 and at most kMaxPacket: large packets
// while much remains (few messages for rank 0), shrinking to single
// skirmishes at the end of a batch, where one long packet would keep every
// other worker waiting at the generation barrier. Each worker holds two
// packets at a time (kPacketsInFlight), so its threads start the second
// while the first one's results travel (docs/PERFORMANCE.md, "Cluster").
// A fixed size (MICRO3D_MPI_PACKET, for tests and measurements) replaces
// the rule; the results never depend on it.
#include <algorithm>
#include <cstdint>

namespace micro3d::cluster {

inline constexpr int kMaxPacket = 4096;
inline constexpr int kPacketsInFlight = 2;

inline int packet_size(std::int64_t remaining, int worker_threads, int total_threads,
                       int fixed_size) {
  if (remaining <= 0) return 0;
  if (fixed_size > 0) return static_cast<int>(std::min<std::int64_t>(fixed_size, remaining));
  const std::int64_t share = 2 * static_cast<std::int64_t>(std::max(1, total_threads));
  const std::int64_t p = (remaining * std::max(1, worker_threads) + share - 1) / share;
  return static_cast<int>(
      std::clamp<std::int64_t>(p, 1, std::min<std::int64_t>(kMaxPacket, remaining)));
}

}  // namespace micro3d::cluster
