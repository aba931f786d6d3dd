#include "cluster/dispatcher.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "cluster/packet_plan.hpp"
#include "rundir/interrupt.hpp"

namespace micro3d::cluster {
namespace {

constexpr std::chrono::microseconds kPoll{500};

std::string this_host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

}  // namespace

namespace {

// MICRO3D_MPI_PACKET, read for every batch (the benchmark varies it).
int fixed_packet() {
  const char* fixed = std::getenv("MICRO3D_MPI_PACKET");
  return fixed && *fixed ? std::max(1, std::atoi(fixed)) : 0;
}

}  // namespace

Dispatcher::Dispatcher(Transport& transport) : transport_(transport) {
  workers_.resize(transport_.size() - 1);
  int hellos = 0;
  while (hellos < static_cast<int>(workers_.size())) {
    if (stop_pending()) throw EvaluationInterrupted();
    const std::optional<Message> m = transport_.receive(kPoll);
    if (!m) continue;
    if (m->tag != Tag::kHello) throw std::runtime_error("cluster: expected a worker's hello");
    ByteReader in(m->bytes);
    WorkerInfo& w = workers_.at(m->rank - 1);
    w.rank = m->rank;
    w.threads = static_cast<int>(std::max<std::uint32_t>(1, in.u32()));
    w.pid = in.u64();
    w.host = in.text();
    total_threads_ += w.threads;
    ++hellos;
  }
}

std::uint32_t Dispatcher::define(RecipeKind kind, const std::vector<char>& recipe) {
  const std::uint32_t id = next_recipe_++;
  for (const WorkerInfo& w : workers_) {
    ByteWriter out;
    out.u32(id);
    out.u32(static_cast<std::uint32_t>(kind));
    std::vector<char> bytes = out.take();
    bytes.insert(bytes.end(), recipe.begin(), recipe.end());
    transport_.send(w.rank, Tag::kDefine, std::move(bytes));
  }
  return id;
}

void Dispatcher::forget(std::uint32_t id) {
  for (const WorkerInfo& w : workers_) {
    ByteWriter out;
    out.u32(id);
    transport_.send(w.rank, Tag::kForget, out.take());
  }
}

void Dispatcher::run(std::uint32_t id, int generation, int tasks,
                     const std::function<void(int, ByteWriter&)>& write_task, int doubles_per_task,
                     std::span<double> out, std::span<const int> order, BatchStats* stats) {
  if (tasks <= 0) return;
  if (stats) stats->task_micros.assign(tasks, 0);
  const int fixed = fixed_packet();
  struct Packet {
    int worker = 0;
    std::vector<int> tasks;  // by slot
    int left = 0;
  };
  std::map<std::uint64_t, Packet> in_flight;
  std::vector<int> held(workers_.size(), 0);  // each worker's unfinished tasks
  int next = 0, done = 0;
  auto task_at = [&](int k) { return order.empty() ? k : order[k]; };
  // Tops worker w up (cluster/packet_plan.hpp).
  auto feed = [&](int w) {
    for (int n; (n = packet_size(tasks - next, workers_[w].threads, total_threads_, held[w],
                                 fixed)) > 0;) {
      const std::uint64_t packet = next_packet_++;
      ByteWriter msg;
      msg.u64(packet);
      msg.u32(id);
      msg.i32(generation);
      msg.u32(static_cast<std::uint32_t>(n));
      Packet& p = in_flight[packet];
      p.worker = w;
      p.left = n;
      for (int k = 0; k < n; ++k) {
        const int t = task_at(next++);
        p.tasks.push_back(t);
        write_task(t, msg);
      }
      if (stats) ++stats->packets, stats->bytes_sent += msg.bytes().size();
      transport_.send(workers_[w].rank, Tag::kWork, msg.take());
      held[w] += n;
    }
  };
  for (std::size_t w = 0; w < workers_.size(); ++w) feed(static_cast<int>(w));
  while (done < tasks) {
    if (stop_pending()) throw EvaluationInterrupted();
    const std::optional<Message> m = transport_.receive(kPoll);
    if (!m) continue;
    if (m->tag == Tag::kError) {
      ByteReader in(m->bytes);
      throw std::runtime_error("worker rank " + std::to_string(m->rank) + ": " + in.text());
    }
    if (m->tag != Tag::kResult)
      throw std::runtime_error("cluster: unexpected message from rank " + std::to_string(m->rank));
    const auto arrived = std::chrono::steady_clock::now();
    if (stats) stats->bytes_received += m->bytes.size(), ++stats->result_messages;
    ByteReader in(m->bytes);
    for (std::uint32_t k = 0, n = in.u32(); k < n; ++k) {
      const std::uint64_t packet = in.u64();
      const std::uint32_t slot = in.u32();
      const std::uint32_t doubles = in.u32();
      const auto it = in_flight.find(packet);
      if (it == in_flight.end()) {  // a task of a batch given up earlier
        for (std::uint32_t d = 0; d <= doubles; ++d) d < doubles ? (void)in.f64() : (void)in.u32();
        continue;
      }
      if (static_cast<int>(doubles) != doubles_per_task || slot >= it->second.tasks.size())
        throw std::runtime_error("cluster: malformed result from rank " + std::to_string(m->rank));
      const int t = it->second.tasks[slot];
      for (int d = 0; d < doubles_per_task; ++d) out[t * doubles_per_task + d] = in.f64();
      const std::uint32_t micros = in.u32();
      if (stats) stats->task_micros[t] = micros;
      --held[it->second.worker];
      ++done;
      if (--it->second.left == 0) in_flight.erase(it);
    }
    feed(m->rank - 1);
    if (stats)
      stats->handling_us +=
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - arrived)
              .count();
  }
}

void Dispatcher::stop_workers() {
  for (const WorkerInfo& w : workers_) transport_.send(w.rank, Tag::kStop, {});
  transport_.flush();
}

std::vector<WorkerInfo> Dispatcher::vanished_local_workers() const {
  const std::string host = this_host();
  std::vector<WorkerInfo> gone;
  for (const WorkerInfo& w : workers_)
    if (w.host == host && ::kill(static_cast<pid_t>(w.pid), 0) != 0 && errno == ESRCH)
      gone.push_back(w);
  return gone;
}

}  // namespace micro3d::cluster
