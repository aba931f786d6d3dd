// The micro problem and whole runs: objectives, thread-count invariance,
// resume equivalence (also after a kill), and a short run that improves.
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "base/input_error.hpp"
#include "micro/evaluation_batches.hpp"
#include "micro/experiment_setup.hpp"
#include "micro/micro_problem.hpp"
#include "micro/run_yaml.hpp"
#include "rundir/background_writer.hpp"
#include "rundir/evolution_run.hpp"
#include "rundir/run_files.hpp"
#include "sim/chromosome.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

MicroProblemSpec quick_spec(int threads, std::uint64_t seed = 1) {
  const ExperimentSpec e = load_experiment(MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml");
  return make_problem_spec(test::paper_config(), e, seed, threads);
}

std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("micro3d_evolve_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p.string();
}

// Shared placements: every run, whatever its seed, plays the same maps;
// with `once` each run draws its own.
TEST(MicroProblem, SharedPlacementsAreTheSameForEverySeed) {
  ExperimentSpec e = load_experiment(MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml");
  ASSERT_EQ(e.placements, Placements::kShared);
  const MicroProblem a(make_problem_spec(test::paper_config(), e, 1, 1));
  const MicroProblem b(make_problem_spec(test::paper_config(), e, 7, 1));
  for (int s = 0; s < 3; ++s) EXPECT_EQ(a.placement_seed(s, 0), b.placement_seed(s, 0));
  e.placement_seed += 1;
  const MicroProblem c(make_problem_spec(test::paper_config(), e, 1, 1));
  EXPECT_NE(a.placement_seed(0, 0), c.placement_seed(0, 0));
  e.placements = Placements::kOnce;
  const MicroProblem d(make_problem_spec(test::paper_config(), e, 1, 1));
  const MicroProblem f(make_problem_spec(test::paper_config(), e, 7, 1));
  EXPECT_NE(d.placement_seed(0, 0), f.placement_seed(0, 0));
}

std::string slurp(const std::string& path) {
  return read_file(path);
}

TEST(MicroProblem, ObjectivesAreScenarioMeansFromTheEvolvingSide) {
  MicroProblemSpec spec = quick_spec(1);
  MicroProblem problem(spec);
  Genome g(kChromosomeBits, 0);
  for (int i = 0; i < kChromosomeBits; i += 3) g[i] = 1;
  std::vector<double> out(2);
  problem.evaluate(std::vector<Genome>{g}, 0, out);
  double dd = 0, sv = 0;
  Chromosome c{};
  std::copy(g.begin(), g.end(), c.begin());
  for (int s = 0; s < 3; ++s) {
    SkirmishModel model = spec.model;
    model.controllers[kPlayer] = decode(c);
    const Outcome o = run_skirmish(model, spec.scenarios[s], problem.placement_seed(s, 0));
    dd += o.damage_done / 3, sv += o.survival / 3;
  }
  EXPECT_DOUBLE_EQ(out[0], dd);
  EXPECT_DOUBLE_EQ(out[1], sv);
}

// Split into batches for progress, an evaluation gives one call's bits, and
// reports after each batch the genomes done so far.
TEST(MicroProblem, BatchedEvaluationGivesOneCallsBits) {
  MicroProblem problem(quick_spec(1));
  const std::size_t batch = evaluation_batch_size(problem);
  ASSERT_EQ(batch, 64u / problem.spec().scenarios.size());
  std::vector<Genome> genomes;
  std::mt19937_64 rng(5);
  for (std::size_t g = 0; g < 2 * batch + 3; ++g) {
    Genome genome(kChromosomeBits);
    for (auto& bit : genome) bit = static_cast<std::uint8_t>(rng() & 1);
    genomes.push_back(genome);
  }
  std::vector<double> whole(2 * genomes.size()), batched(whole.size());
  problem.evaluate(genomes, 2, whole);
  std::vector<std::size_t> reported;
  evaluate_in_batches(
      problem, genomes, batched,
      [&](std::span<const Genome> g, std::span<double> out) { problem.evaluate(g, 2, out); },
      [&](std::size_t done) { reported.push_back(done); });
  EXPECT_EQ(reported, (std::vector<std::size_t>{batch, 2 * batch, 2 * batch + 3}));
  for (std::size_t k = 0; k < whole.size(); ++k)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(whole[k]), std::bit_cast<std::uint64_t>(batched[k]))
        << k;
}

TEST(MicroProblem, PlacementsAreFixedOrRedrawn) {
  MicroProblemSpec spec = quick_spec(1);
  MicroProblem fixed(spec);
  EXPECT_EQ(fixed.placement_seed(0, 0), fixed.placement_seed(0, 5));
  EXPECT_NE(fixed.placement_seed(0, 0), fixed.placement_seed(1, 0));
  spec.redraw_placements = true;
  MicroProblem redrawn(spec);
  EXPECT_NE(redrawn.placement_seed(0, 0), redrawn.placement_seed(0, 5));
  EXPECT_EQ(redrawn.evaluation_epoch(5), 5u);
}

TEST(MicroProblem, ThreadCountDoesNotChangeABit) {
  std::vector<Genome> genomes;
  Rng rng(17);
  for (int k = 0; k < 9; ++k) {
    Genome g(kChromosomeBits);
    for (auto& b : g) b = static_cast<std::uint8_t>(rng.next() >> 63);
    genomes.push_back(g);
  }
  MicroProblem one(quick_spec(1)), two(quick_spec(2)), five(quick_spec(5));
  std::vector<double> a(18), b(18), c(18);
  one.evaluate(genomes, 0, a);
  two.evaluate(genomes, 0, b);
  five.evaluate(genomes, 0, c);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

RunSettings settings_for(const std::string& dir, int generations, bool resume) {
  const ExperimentSpec e = load_experiment(MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml");
  RunSettings s;
  s.dir = dir;
  s.generations = generations;
  s.resume = resume;
  s.run_yaml = "run: {}\n";
  s.ga = {e.population, e.crossover_probability, e.mutation_probability};
  s.seed = 1;
  s.progress = false;
  return s;
}

TEST(EvolutionRun, ResumedRunEndsIdenticalToAStraightOne) {
  const std::string straight = temp_dir("straight"), split = temp_dir("split");
  MicroProblem p1(quick_spec(2)), p2(quick_spec(1)), p3(quick_spec(2));
  run_evolution(p1, settings_for(straight, 6, false));
  run_evolution(p2, settings_for(split, 3, false));
  run_evolution(p3, settings_for(split, 6, true));
  for (const char* f : {"front.csv", "population/gen-005.csv", "population/gen-002.csv"})
    EXPECT_EQ(slurp(straight + "/" + f), slurp(split + "/" + f)) << f;
  // The table matches but for the wall-clock column.
  auto without_seconds = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  EXPECT_EQ(without_seconds(slurp(straight + "/generations.csv")),
            without_seconds(slurp(split + "/generations.csv")));
  fs::remove_all(straight);
  fs::remove_all(split);
}

TEST(EvolutionRun, ResumesFromTheLastCheckpointAfterAKill) {
  // A kill between a generation's data files and its checkpoint leaves the
  // files of generation g + 1 and the checkpoint of g: resuming redoes g + 1.
  const std::string straight = temp_dir("straight2"), killed = temp_dir("killed");
  MicroProblem p1(quick_spec(2)), p2(quick_spec(2)), p3(quick_spec(2));
  run_evolution(p1, settings_for(straight, 5, false));
  run_evolution(p2, settings_for(killed, 3, false));
  const std::string checkpoint = slurp(killed + "/checkpoint.json");
  MicroProblem p4(quick_spec(2));
  run_evolution(p4, settings_for(killed, 4, true));
  write_file_atomically(killed + "/checkpoint.json",
                        checkpoint);  // as if killed before it was written
  run_evolution(p3, settings_for(killed, 5, true));
  EXPECT_EQ(slurp(straight + "/front.csv"), slurp(killed + "/front.csv"));
  EXPECT_EQ(slurp(straight + "/population/gen-004.csv"), slurp(killed + "/population/gen-004.csv"));
  fs::remove_all(straight);
  fs::remove_all(killed);
}

TEST(EvolutionRun, WritesEveryFileAndAShortRunImproves) {
  const std::string dir = temp_dir("files");
  MicroProblem p(quick_spec(2));
  run_evolution(p, settings_for(dir, 8, false));
  for (const char* f : {"run.yaml", "generations.csv", "front.csv", "checkpoint.json",
                        "population/gen-000.csv", "population/gen-007.csv"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos)
        << "leftover " << entry.path();
  const auto front = read_population_csv(dir + "/front.csv", {"damage_done", "survival"});
  ASSERT_FALSE(front.empty());
  for (const auto& ind : front) {
    EXPECT_EQ(ind.rank, 0);
    EXPECT_EQ(ind.genome.size(), static_cast<std::size_t>(kChromosomeBits));
  }
  const auto gen7 =
      read_population_csv(dir + "/population/gen-007.csv", {"damage_done", "survival"});
  EXPECT_EQ(gen7.size(), 16u);
  const Checkpoint c = read_checkpoint(dir + "/checkpoint.json", kChromosomeBits, 2);
  ASSERT_EQ(c.history.size(), 8u);
  EXPECT_GT(c.history.back().hypervolume, c.history.front().hypervolume);
  EXPECT_EQ(c.history.back().evaluations, 8u * 16u);
  fs::remove_all(dir);
}

// The population CSV's own tests: tests/run_directory_test.cpp.
TEST(RunFiles, MalformedCheckpointsAreInputErrors) {
  const std::string dir = temp_dir("malformed");
  fs::create_directories(dir);
  write_file_atomically(dir + "/c.json", "{\"format\": \"micro3d-checkpoint\", \"version\": 2}");
  EXPECT_THROW(read_checkpoint(dir + "/c.json", 4, 2), InputError);
  write_file_atomically(dir + "/c.json", "[1, 2");
  EXPECT_THROW(read_checkpoint(dir + "/c.json", 4, 2), InputError);
  fs::remove_all(dir);
}

TEST(FrontMember, ChosenByIdOrExtreme) {
  const std::string dir = temp_dir("front");
  fs::create_directories(dir);
  std::vector<Individual> front(3);
  for (int k = 0; k < 3; ++k) {
    front[k].id = 10 + k;
    front[k].genome.assign(kChromosomeBits, static_cast<std::uint8_t>(k == 1));
  }
  front[0].objectives = {0.9, 0.1};
  front[1].objectives = {0.2, 1.0};
  front[2].objectives = {0.5, 0.5};
  write_file_atomically(dir + "/front.csv", population_csv(front, {"damage_done", "survival"}));
  EXPECT_EQ(front_member_controller(dir + "/front.csv", "most-damage-done", {})
                .blocks[0]
                .params.fields[0]
                .c,
            -10000.0);
  EXPECT_EQ(
      front_member_controller(dir + "/front.csv", "most-survival", {}).blocks[0].params.fields[0].c,
      10000.0);
  EXPECT_EQ(front_member_controller(dir + "/front.csv", "11", {}).blocks[0].params.fields[0].c,
            10000.0);
  EXPECT_THROW(front_member_controller(dir + "/front.csv", "99", {}), InputError);
  EXPECT_THROW(front_member_controller(dir + "/front.csv", "best", {}), InputError);
  fs::remove_all(dir);
}

// The run's files are written on a thread of their own, one generation's
// after the other's, and a failed write is not lost.
TEST(BackgroundWriter, JobsRunInOrderAndErrorsReachTheRun) {
  BackgroundWriter writer;
  std::string order;
  writer.submit([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    order += 'a';
  });
  writer.submit([&] { order += 'b'; });  // waits for the first
  writer.wait();
  EXPECT_EQ(order, "ab");
  writer.submit([] { throw std::runtime_error("disk full"); });
  EXPECT_THROW(writer.wait(), std::runtime_error);
  writer.submit([] { throw std::runtime_error("disk full"); });
  EXPECT_THROW(writer.submit([] {}), std::runtime_error);  // reported by the next job
  writer.wait();
}

TEST(RunConfig, TheFirstDifferenceIsNamedByItsKeyPath) {
  EXPECT_EQ(first_yaml_difference("a: {b: 1, c: [1, 2]}", "a: {b: 1, c: [1, 2]}"), "");
  EXPECT_EQ(first_yaml_difference("a: {b: 1, c: [1, 2]}", "a: {b: 1, c: [1, 3]}"),
            "a.c[1]: 2 against 3");
  EXPECT_EQ(first_yaml_difference("a: {b: 1}", "a: {b: 1, d: x}"), "a.d: (absent) against x");
  EXPECT_EQ(first_yaml_difference("a: {b: 1, d: x}", "a: {b: 1}"), "a.d: x against (absent)");
  EXPECT_EQ(first_yaml_difference("a: [1]", "a: [1, 2]"), "a: 1 items against 2");
  EXPECT_EQ(first_yaml_difference("a: {b: 80}", "a: {b: [80]}"), "a.b: 80 against [80]");
}

TEST(RunConfig, AChangedRunConfigurationIsRefusedNamingTheKey) {
  const std::string config =
      "experiment: {name: e}\nga: {population: 8}\nsimulator: {units: {FVulture: {hp: 80}}}\n";
  const std::string dir = temp_dir("run-config");
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/run.yaml") << run_yaml_text(config, 7, 3, "e.yaml", "configs"); }
  const StoredRun stored = read_stored_run(dir + "/run.yaml");
  EXPECT_NO_THROW(require_same_run_config(dir, stored, config, kEvolutionBlocks, "x"));
  std::string changed = config;
  changed.replace(changed.find("80"), 2, "40");
  try {
    require_same_run_config(dir, stored, changed, kEvolutionBlocks, "it cannot be resumed");
    FAIL() << "a changed hp was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir +
                  ": the run was made with a different configuration "
                  "(simulator.units.FVulture.hp: 80 against 40 now); it cannot be resumed");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace micro3d
