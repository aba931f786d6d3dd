#include "cluster/worker.hpp"

#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "cluster/micro_recipe.hpp"
#include "cluster/wire.hpp"
#include "nsga2/parallel.hpp"

namespace micro3d::cluster {
namespace {

// A problem or game rebuilt from its recipe, with the placements of the
// generation its packets last asked for.
struct Recipe {
  RecipeKind kind = RecipeKind::kProblem;
  std::unique_ptr<MicroProblem> problem;
  std::unique_ptr<MicroGame> game;
  int placed_generation = -1;
  std::shared_ptr<const std::vector<std::vector<UnitPlacement>>> placements;
};

struct Task {
  int scenario = 0;
  Genome genomes[2];
};

// A packet being played: each task's result is sent when it is done.
struct Job {
  std::uint64_t packet = 0;
  std::shared_ptr<Recipe> recipe;
  std::shared_ptr<const std::vector<std::vector<UnitPlacement>>> placements;
  int generation = 0;
  std::vector<Task> tasks;
  std::vector<double> results;
  std::vector<std::uint32_t> micros;
  std::mutex error_mutex;
  std::string error;
};

int doubles_per_task(RecipeKind kind) {
  return kind == RecipeKind::kProblem ? 2 : 4;
}

void play(Job& job, int t) {
  const Task& task = job.tasks[t];
  double* out = job.results.data() + t * doubles_per_task(job.recipe->kind);
  if (job.recipe->kind == RecipeKind::kProblem) {
    const SideObjectives o =
        job.recipe->problem->play(task.genomes[0], (*job.placements).at(task.scenario));
    out[0] = o.damage_done, out[1] = o.survival;
  } else {
    GamePairing pairing{{&task.genomes[0], &task.genomes[1]}, task.scenario};
    GameResult result;
    job.recipe->game->play({&pairing, 1}, job.generation, {&result, 1});
    for (int side = 0; side < kGameSides; ++side)
      for (int k = 0; k < 2; ++k) out[2 * side + k] = result.objectives[side].at(k);
  }
}

// Threads playing the tasks of every job held, oldest job first.
class Pool {
 public:
  explicit Pool(int threads) {
    for (int k = 0; k < threads; ++k) threads_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void submit(std::shared_ptr<Job> job) {
    {
      std::lock_guard lock(mutex_);
      for (int t = 0; t < static_cast<int>(job->tasks.size()); ++t) queue_.push_back({job, t});
    }
    wake_.notify_all();
  }
  // The tasks finished since the last call (each job and slot), waiting
  // at most `wait` for the first.
  std::vector<std::pair<std::shared_ptr<Job>, int>> finished(std::chrono::microseconds wait) {
    std::unique_lock lock(mutex_);
    done_cv_.wait_for(lock, wait, [this] { return !done_.empty(); });
    std::vector<std::pair<std::shared_ptr<Job>, int>> out(done_.begin(), done_.end());
    done_.clear();
    return out;
  }

 private:
  void work() {
    for (;;) {
      std::pair<std::shared_ptr<Job>, int> item;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
        if (closing_) return;
        item = std::move(queue_.front());
        queue_.pop_front();
      }
      Job& job = *item.first;
      const auto start = std::chrono::steady_clock::now();
      try {
        play(job, item.second);
      } catch (const std::exception& e) {
        std::lock_guard lock(job.error_mutex);
        if (job.error.empty()) job.error = e.what();
      }
      job.micros[item.second] =
          static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                         std::chrono::steady_clock::now() - start)
                                         .count());
      {
        std::lock_guard lock(mutex_);
        done_.push_back(std::move(item));
      }
      done_cv_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_cv_;
  std::deque<std::pair<std::shared_ptr<Job>, int>> queue_;
  std::deque<std::pair<std::shared_ptr<Job>, int>> done_;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

class Worker {
 public:
  Worker(Transport& transport, int threads) : transport_(transport), pool_(threads) {}

  // Handles one message from rank 0; false after kStop.
  bool handle(const Message& m) {
    ByteReader in(m.bytes);
    switch (m.tag) {
      case Tag::kDefine: {
        const std::uint32_t id = in.u32();
        auto r = std::make_shared<Recipe>();
        r->kind = static_cast<RecipeKind>(in.u32());
        // One thread per skirmish: the pool, not the problem, runs them.
        if (r->kind == RecipeKind::kProblem)
          r->problem = std::make_unique<MicroProblem>(problem_from_recipe(in, 1));
        else if (r->kind == RecipeKind::kGame)
          r->game = std::make_unique<MicroGame>(game_from_recipe(in, 1));
        else
          throw std::runtime_error("unknown recipe kind");
        recipes_[id] = std::move(r);
        return true;
      }
      case Tag::kForget:
        recipes_.erase(in.u32());
        return true;
      case Tag::kWork:
        pool_.submit(job(in));
        return true;
      case Tag::kStop:
        return false;
      default:
        throw std::runtime_error("unexpected message from rank 0");
    }
  }

  // Sends the results of the tasks finished meanwhile, in one message,
  // waiting at most `wait` for the first.
  void reply(std::chrono::microseconds wait) {
    const auto finished = pool_.finished(wait);
    if (finished.empty()) return;
    ByteWriter out;
    out.u32(static_cast<std::uint32_t>(finished.size()));
    for (const auto& [job, t] : finished) {
      {
        std::lock_guard lock(job->error_mutex);
        if (!job->error.empty()) throw std::runtime_error(job->error);
      }
      const int d = doubles_per_task(job->recipe->kind);
      out.u64(job->packet);
      out.u32(static_cast<std::uint32_t>(t));
      out.u32(static_cast<std::uint32_t>(d));
      for (int k = 0; k < d; ++k) out.f64(job->results[t * d + k]);
      out.u32(job->micros[t]);
    }
    transport_.send(0, Tag::kResult, out.take());
  }

 private:
  std::shared_ptr<Job> job(ByteReader& in) {
    auto job = std::make_shared<Job>();
    job->packet = in.u64();
    const auto it = recipes_.find(in.u32());
    if (it == recipes_.end()) throw std::runtime_error("work for an unknown recipe");
    job->recipe = it->second;
    job->generation = in.i32();
    Recipe& r = *job->recipe;
    job->tasks.resize(in.u32());
    for (Task& t : job->tasks) {
      t.scenario = static_cast<int>(in.u32());
      if (r.kind == RecipeKind::kProblem) {
        t.genomes[0] = in.genome(r.problem->genome_bits());
      } else {
        for (int side = 0; side < kGameSides; ++side)
          t.genomes[side] = in.genome(r.game->genome_bits(side));
      }
    }
    if (r.kind == RecipeKind::kProblem) {
      if (r.placed_generation != job->generation || !r.placements) {
        r.placements = std::make_shared<const std::vector<std::vector<UnitPlacement>>>(
            r.problem->placements(job->generation));
        r.placed_generation = job->generation;
      }
      job->placements = r.placements;
    }
    const int d = doubles_per_task(r.kind);
    job->results.assign(job->tasks.size() * d, 0);
    job->micros.assign(job->tasks.size(), 0);
    return job;
  }

  Transport& transport_;
  Pool pool_;
  std::map<std::uint32_t, std::shared_ptr<Recipe>> recipes_;
};

std::string host_name() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

}  // namespace

int worker_threads(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--threads" && k + 1 < argc) return std::max(1, std::atoi(argv[k + 1]));
    if (a.rfind("--threads=", 0) == 0) return std::max(1, std::atoi(a.c_str() + 10));
  }
  // Ranks sharing a node share its cores (Open MPI's and MPICH's names).
  for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
    if (const char* e = std::getenv(v); e && std::atoi(e) > 1)
      return std::max(1, default_thread_count() / std::atoi(e));
  return default_thread_count();
}

int serve(Transport& transport, int threads) {
  {
    ByteWriter hello;
    hello.u32(static_cast<std::uint32_t>(threads));
    hello.u64(static_cast<std::uint64_t>(::getpid()));
    hello.text(host_name());
    transport.send(0, Tag::kHello, hello.take());
  }
  try {
    Worker worker(transport, threads);
    for (;;) {
      // Messages first (a packet queued early keeps the threads busy),
      // then whatever finished meanwhile.
      while (std::optional<Message> m = transport.receive(std::chrono::microseconds(0)))
        if (!worker.handle(*m)) {
          transport.flush();
          return 0;
        }
      worker.reply(std::chrono::microseconds(500));
    }
  } catch (const std::exception& e) {
    const std::string what = e.what();
    std::fprintf(stderr, "micro3d: worker rank %d: error: %s\n", transport.rank(), what.c_str());
    ByteWriter out;
    out.text(what);
    transport.send(0, Tag::kError, out.take());
    transport.flush();
    return 1;
  }
}

}  // namespace micro3d::cluster
