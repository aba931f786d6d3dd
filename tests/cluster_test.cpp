// Master/worker evaluation without MPI: the message format, the recipes
// (a worker's rebuilt problem and game give the same bits as rank 0's), the
// packet rule, and the whole protocol (dispatcher, cluster back-end, worker
// loop) over in-process transports: the same objectives as a local
// evaluation for any number of workers, threads and packet size, and a
// worker's error reported with its rank. The same code runs under mpirun
// in mpi_cli_test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <thread>

#include "base/rng.hpp"
#include "cluster/cluster_backend.hpp"
#include "cluster/dispatcher.hpp"
#include "cluster/loopback_transport.hpp"
#include "cluster/micro_recipe.hpp"
#include "cluster/packet_plan.hpp"
#include "cluster/worker.hpp"
#include "loaders/controller_writer.hpp"
#include "micro/coevolution_setup.hpp"
#include "micro/experiment_setup.hpp"
#include "nsga2/parallel.hpp"
#include "sim/chromosome.hpp"
#include "tests/test_support.hpp"

namespace micro3d::cluster {
namespace {

std::vector<Genome> genomes(int count, std::uint64_t seed) {
  return random_genomes(count, kChromosomeBits, seed);
}

MicroProblemSpec quick_problem(const std::string& file = "quick.yaml", int random = 0) {
  const ExperimentSpec e = load_experiment(MICRO3D_TEST_CONFIG_DIR "/experiments/" + file);
  return evaluation_problem_spec(test::paper_config(), e, random, 1, 2);
}

std::vector<double> local_objectives(const MicroProblemSpec& spec, const std::vector<Genome>& g,
                                     int generation) {
  MicroProblem problem(spec);
  std::vector<double> out(2 * g.size());
  problem.evaluate(g, generation, out);
  return out;
}

// Doubles compared by their bits, not their values.
void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_EQ(std::memcmp(&a[k], &b[k], sizeof(double)), 0) << k << ": " << a[k] << " " << b[k];
}

TEST(ClusterWire, GenomesAndNumbersComeBackExactly) {
  ByteWriter w;
  const Genome g = genomes(1, 3)[0];
  w.genome(g);
  w.f64(0.1 + 0.2);
  const std::string text("a\0b", 3);
  w.text(text);
  w.u32(7);
  ByteReader r(w.bytes());
  EXPECT_EQ(r.genome(g.size()), g);
  EXPECT_EQ(r.f64(), 0.1 + 0.2);
  EXPECT_EQ(r.text(), text);
  EXPECT_EQ(r.u32(), 7u);
  EXPECT_TRUE(r.done());
  EXPECT_EQ(w.bytes().size(), (g.size() + 7) / 8 + 8 + 8 + 3 + 4);  // 226 bits in 29 bytes
  EXPECT_THROW(r.u32(), std::runtime_error);
}

TEST(ClusterRecipe, AProblemRebuiltFromItsRecipeScoresTheSameBits) {
  // The quick experiment; against a parameter file (non-integer exponents)
  // with placements redrawn every generation; a mixed side.
  ExperimentSpec kiting = load_experiment(MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml");
  kiting.fixed.kind = FixedController::Kind::kParams;
  kiting.fixed.path = MICRO3D_TEST_CONFIG_DIR "/controllers/kiting.yaml";
  kiting.placements = Placements::kEveryGeneration;
  const std::vector<MicroProblemSpec> specs = {
      quick_problem(), make_problem_spec(test::paper_config(), kiting, 3, 1),
      quick_problem("mixed-quick.yaml")};
  for (const MicroProblemSpec& spec : specs) {
    const std::vector<char> recipe = problem_recipe(test::paper_config(), spec);
    ByteReader in(recipe);
    const MicroProblemSpec rebuilt = problem_from_recipe(in, 1);
    EXPECT_TRUE(in.done());
    const int fixed = 1 - spec.evolving_side;
    EXPECT_EQ(side_controller_yaml(rebuilt.model.controllers[fixed], rebuilt.model.types),
              side_controller_yaml(spec.model.controllers[fixed], spec.model.types));
    const MicroProblem problem(rebuilt);
    const std::vector<Genome> g = random_genomes(4, problem.genome_bits(), 11);
    expect_same_bits(local_objectives(rebuilt, g, 3), local_objectives(spec, g, 3));
  }
}

TEST(ClusterRecipe, AGameRebuiltFromItsRecipePlaysTheSameBits) {
  const CoevolutionSpec c =
      load_coevolution(MICRO3D_TEST_CONFIG_DIR "/experiments/coevolution-quick.yaml");
  const MicroGameSpec spec = make_game_spec(test::paper_config(), c, 5, 1);
  const std::vector<char> recipe = game_recipe(test::paper_config(), spec);
  ByteReader in(recipe);
  MicroGame rebuilt(game_from_recipe(in, 1));
  MicroGame original(spec);
  const std::vector<Genome> g = genomes(2, 4);
  const std::vector<GamePairing> pairings = {{{&g[0], &g[1]}, 0}, {{&g[1], &g[0]}, 2}};
  std::vector<GameResult> a(2), b(2);
  rebuilt.play(pairings, 0, a);
  original.play(pairings, 0, b);
  for (int k = 0; k < 2; ++k)
    for (int side = 0; side < kGameSides; ++side)
      expect_same_bits(a[k].objectives[side], b[k].objectives[side]);
}

TEST(ClusterPackets, GuidedSizesTopWorkersUpAndShrinkAtTheEnd) {
  // A worker of 4 threads holds 5 tasks (one a thread, a quarter more).
  EXPECT_EQ(tasks_in_flight(4), 5);
  EXPECT_EQ(tasks_in_flight(1), 2);
  EXPECT_EQ(tasks_in_flight(32), 40);
  // Two workers of 4 and 2 threads: the larger gets twice the tasks.
  EXPECT_EQ(packet_size(1200, 4, 6, 0, 0), 400);
  EXPECT_EQ(packet_size(1200, 2, 6, 0, 0), 200);
  // Near the end, what tops the worker up; nothing for a full one.
  EXPECT_EQ(packet_size(5, 2, 6, 0, 0), 3);
  EXPECT_EQ(packet_size(5, 2, 6, 2, 0), 1);
  EXPECT_EQ(packet_size(500, 4, 6, 5, 0), 0);
  EXPECT_EQ(packet_size(0, 2, 6, 0, 0), 0);
  EXPECT_EQ(packet_size(1 << 30, 32, 32, 0, 0), kMaxPacket);
  EXPECT_EQ(packet_size(10, 2, 6, 0, 3), 3);  // a fixed size
  EXPECT_EQ(packet_size(2, 2, 6, 0, 3), 2);
  // Handing out 100 000 tasks to one of 8 workers takes a few hundred packets.
  std::int64_t remaining = 100000;
  int packets = 0;
  while (remaining > 0) remaining -= packet_size(remaining, 32, 256, 0, 0), ++packets;
  EXPECT_LT(packets, 400);
}

TEST(ClusterWorker, ThreadsFromTheCommandLineElseTheNodesShare) {
  char prog[] = "micro3d", evolve[] = "evolve", opt[] = "--threads", three[] = "3",
       eq[] = "--threads=5";
  char* spaced[] = {prog, evolve, opt, three};
  char* joined[] = {prog, evolve, eq};
  char* none[] = {prog, evolve};
  EXPECT_EQ(worker_threads(4, spaced), 3);
  EXPECT_EQ(worker_threads(3, joined), 5);
  ::unsetenv("MPI_LOCALNRANKS");
  ::setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "1", 1);
  EXPECT_EQ(worker_threads(2, none), default_thread_count());
  ::setenv("OMPI_COMM_WORLD_LOCAL_SIZE", "1000000", 1);  // more ranks than threads: one each
  EXPECT_EQ(worker_threads(2, none), 1);
  ::unsetenv("OMPI_COMM_WORLD_LOCAL_SIZE");
}

// Rank 0 in this thread, workers on threads of their own.
class LoopbackCluster {
 public:
  explicit LoopbackCluster(std::vector<int> worker_threads)
      : net_(static_cast<int>(worker_threads.size()) + 1), master_(net_, 0) {
    for (std::size_t w = 0; w < worker_threads.size(); ++w) {
      endpoints_.push_back(std::make_unique<LoopbackNetwork::Endpoint>(net_, int(w) + 1));
      threads_.emplace_back(
          [this, w, t = worker_threads[w]] { codes_[w] = serve(*endpoints_[w], t); });
    }
    dispatcher_ = std::make_unique<Dispatcher>(master_);
    backend_ = std::make_unique<ClusterBackend>(*dispatcher_);
  }
  ~LoopbackCluster() {
    dispatcher_->stop_workers();
    for (auto& t : threads_) t.join();
  }
  ClusterBackend& backend() { return *backend_; }
  Dispatcher& dispatcher() { return *dispatcher_; }
  LoopbackNetwork::Endpoint& master() { return master_; }

 private:
  LoopbackNetwork net_;
  LoopbackNetwork::Endpoint master_;
  std::vector<std::unique_ptr<LoopbackNetwork::Endpoint>> endpoints_;
  std::vector<std::thread> threads_;
  int codes_[8] = {};
  std::unique_ptr<Dispatcher> dispatcher_;
  std::unique_ptr<ClusterBackend> backend_;
};

TEST(ClusterProtocol, ObjectivesAreLocalBitsForAnyWorkersThreadsAndPacketSize) {
  const MicroProblemSpec spec = quick_problem();
  const std::vector<Genome> g = genomes(10, 2);
  const std::vector<double> local = local_objectives(spec, g, 0);
  for (const char* packet : {"", "1", "7"}) {
    ::setenv("MICRO3D_MPI_PACKET", packet, 1);
    for (const std::vector<int>& threads : {std::vector<int>{1}, {2, 1}, {1, 3, 2}}) {
      LoopbackCluster cluster(threads);
      const std::unique_ptr<MicroProblem> problem =
          cluster.backend().micro_problem(test::paper_config(), spec);
      std::vector<double> out(2 * g.size());
      problem->evaluate(g, 0, out);
      expect_same_bits(out, local);
      // Again (tasks now ordered by the scenarios' measured times).
      problem->evaluate(g, 0, out);
      expect_same_bits(out, local);
      EXPECT_GT(cluster.backend().last_batch().packets, 0);
    }
  }
  ::unsetenv("MICRO3D_MPI_PACKET");
}

TEST(ClusterProtocol, GamesArePlayedAsLocally) {
  const CoevolutionSpec c =
      load_coevolution(MICRO3D_TEST_CONFIG_DIR "/experiments/coevolution-quick.yaml");
  const MicroGameSpec spec = make_game_spec(test::paper_config(), c, 5, 1);
  const std::vector<Genome> g = genomes(3, 8);
  std::vector<GamePairing> pairings;
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 3; ++s) pairings.push_back({{&g[a], &g[(a + 1) % 3]}, s});
  MicroGame local(spec);
  std::vector<GameResult> expected(pairings.size()), got(pairings.size());
  local.play(pairings, 0, expected);
  LoopbackCluster cluster({2, 1});
  const std::unique_ptr<MicroGame> game = cluster.backend().micro_game(test::paper_config(), spec);
  game->play(pairings, 0, got);
  for (std::size_t k = 0; k < pairings.size(); ++k)
    for (int side = 0; side < kGameSides; ++side)
      expect_same_bits(got[k].objectives[side], expected[k].objectives[side]);
}

TEST(ClusterProtocol, AWorkerErrorNamesItsRank) {
  LoopbackCluster cluster({1, 1});
  // A recipe no worker can parse (a world file that is not YAML).
  SimConfig broken = test::paper_config();
  broken.world_text = "[";
  const std::uint32_t id =
      cluster.dispatcher().define(RecipeKind::kProblem, problem_recipe(broken, quick_problem()));
  std::vector<double> out(2);
  try {
    cluster.dispatcher().run(
        id, 0, 1, [](int, ByteWriter& w) { w.u32(0), w.genome(Genome(kChromosomeBits)); }, 2, out);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("worker rank "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("world.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace micro3d::cluster
