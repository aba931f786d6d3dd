#pragma once
// The messages of master/worker evaluation and the one thing that carries
// them. Rank 0 (the master) runs the algorithm and sends work; ranks 1..N-1
// (workers) rebuild problems from recipes and return objectives by index:
//
//   worker -> master  kHello   threads (u32), pid (u64), host (text)
//   master -> worker  kDefine  recipe id (u32), kind (u32), recipe bytes
//   master -> worker  kForget  recipe id (u32)
//   master -> worker  kWork    packet id (u64), recipe id, generation (i32),
//                              task count (u32), each task: scenario (u32)
//                              and one genome (problems) or two (games)
//   worker -> master  kResult  count (u32), then for each task finished
//                              since the last kResult: packet id (u64),
//                              slot in the packet (u32), objective count
//                              (u32), the objectives (f64: 2 for a problem,
//                              4 for a game), its wall time (u32, us)
//   worker -> master  kError   what went wrong (text)
//   master -> worker  kStop    (empty)
//
// Only cluster/mpi_transport.cpp knows MPI; everything else talks to this
// interface, so the protocol is the same code under any transport.
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace micro3d::cluster {

enum class Tag : int { kHello = 1, kDefine, kForget, kWork, kResult, kError, kStop };
enum class RecipeKind : std::uint32_t { kProblem = 1, kGame = 2 };

struct Message {
  int rank = 0;  // sender
  Tag tag = Tag::kStop;
  std::vector<char> bytes;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Returns at once; the transport owns the bytes until they are delivered.
  virtual void send(int to, Tag tag, std::vector<char> bytes) = 0;
  // The next message to this rank, waiting at most `wait` (while waiting it
  // sleeps in short steps rather than spinning, so an idle rank 0 leaves
  // its core to a worker).
  virtual std::optional<Message> receive(std::chrono::microseconds wait) = 0;
  // Blocks until every send has been delivered.
  virtual void flush() = 0;
};

}  // namespace micro3d::cluster
