// The micro3d command line, run as a user would: help, version, output, and
// bad input answered with one line on stderr and exit code 2.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli_runner.hpp"

namespace {

using namespace micro3d::test;

TEST(Cli, HelpAndVersion) {
  const CommandResult help = run("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("simulate"), std::string::npos);
  for (const char* sub : {"evolve", "nsga2-bench"}) {
    const CommandResult h = run(std::string(sub) + " --help");
    EXPECT_EQ(h.code, 0) << sub;
    EXPECT_NE(h.out.find("--"), std::string::npos) << sub;
  }
  const CommandResult sim_help = run("simulate --help");
  EXPECT_EQ(sim_help.code, 0);
  EXPECT_NE(sim_help.out.find("--scenario"), std::string::npos);
  const CommandResult version = run("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.out.find("micro3d "), std::string::npos);
}

TEST(Cli, SimulatePrintsTheOutcome) {
  const CommandResult r = run("simulate --scenario zealot-cloud --seed 3");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("damage done"), std::string::npos);
  EXPECT_NE(r.out.find("survival"), std::string::npos);
}

TEST(Cli, SimulateJsonIsOneObjectAndDeterministic) {
  const CommandResult a = run("simulate --scenario random --seed 4 --json");
  const CommandResult b = run("simulate --scenario random --seed 4 --json");
  EXPECT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(lines(a.out), 1);
  EXPECT_EQ(a.out.front(), '{');
  EXPECT_NE(a.out.find("\"damage_done\""), std::string::npos);
  EXPECT_NE(a.out.find("\"kills\""), std::string::npos);
  EXPECT_EQ(a.out, b.out);
}

TEST(Cli, ChromosomeAndTickLimit) {
  const CommandResult r = run("simulate --scenario clump-vs-clump --ticks 5 --json --chromosome " +
                              std::string(226, '1'));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"ticks\":5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("influence-map"), std::string::npos) << r.out;
}

TEST(Cli, BadInputIsOneLineAndExitTwo) {
  expect_bad_input("simulate --scenario nowhere", "unknown scenario 'nowhere'");
  expect_bad_input("simulate", "--scenario");
  expect_bad_input("simulate --scenario random --chromosome 0101",
                   "--chromosome: expected a multiple of 226 characters");
  // 452 bits are two blocks: a side of two unit types, not the random
  // scenario's one.
  expect_bad_input("simulate --scenario random --chromosome " + std::string(452, '0'),
                   "--chromosome: 452 bits for a side of 1 unit type");
  expect_bad_input("simulate --scenario random --chromosome " + std::string(225, '0') + "x",
                   "character 226 is not 0 or 1");
  expect_bad_input("simulate --scenario random --params /no/such/file.yaml",
                   "/no/such/file.yaml: cannot open");
  expect_bad_input("simulate --scenario random --opponent /no/such/file.yaml", "cannot open");
  expect_bad_input("simulate --scenario random --ticks 0", "--ticks");
  expect_bad_input("simulate --scenario random --seed -3", "--seed");
  expect_bad_input("simulate --scenario random --bogus", "--bogus");
  expect_bad_input("frobnicate", "frobnicate");
  expect_bad_input("simulate --scenario random --config-dir /no/such/dir",
                   "/no/such/dir/world.yaml");
  expect_bad_input("simulate --scenario random --chromosome " + std::string(226, '0') +
                       " --params " MICRO3D_TEST_CONFIG_DIR "/baseline.yaml",
                   "excludes");
}

const std::string kQuick = MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml";

TEST(Cli, Nsga2BenchWritesTheFront) {
  const std::string out = temp_path("zdt1.csv");
  const CommandResult r =
      run("nsga2-bench --problem zdt1 --pop 20 --gens 10 --seed 2 --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("hypervolume"), std::string::npos);
  std::ifstream in(out);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "f1,f2");
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    EXPECT_NE(row.find(','), std::string::npos);
  }
  EXPECT_GE(rows, 1);
  std::filesystem::remove(out);
  expect_bad_input("nsga2-bench --problem zdt4 --out " + out, "zdt4");
  expect_bad_input("nsga2-bench --problem zdt1 --pop 1 --out " + out, "--pop");
}

TEST(Cli, EvolveRunsAndRefusesToOverwrite) {
  const std::string dir = temp_path("run");
  const CommandResult r =
      run("evolve --config " + kQuick + " --out " + dir + " --generations 3 --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/front.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/population/gen-002.csv"));
  expect_bad_input("evolve --config " + kQuick + " --out " + dir, "already holds a run");
  expect_bad_input("evolve --config " MICRO3D_TEST_CONFIG_DIR
                   "/experiments/paper-vultures.yaml --out " +
                       dir + " --resume",
                   "different configuration");
  expect_bad_input("evolve --config " + kQuick + " --out " + dir + " --resume --seed 9", "seed");
  const CommandResult more =
      run("evolve --config " + kQuick + " --out " + dir + " --resume --generations 4 --quiet");
  EXPECT_EQ(more.code, 0) << more.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/population/gen-003.csv"));

  // Zealots evolving against a member of that front.
  const std::string zealots = temp_path("zealots.yaml");
  std::ofstream(zealots) << "experiment:\n  name: z\n  evolving_side: opponent\n"
                            "  scenarios: [clump-vs-clump]\n"
                            "  fixed_controller: {front: "
                         << dir
                         << "/front.csv, member: most-damage-done}\n"
                            "  placements: once\n  tick_limit: 100\n"
                            "ga: {population: 4, generations: 2, crossover_probability: 0.9, "
                            "mutation_probability: 0.05}\n";
  const std::string zdir = temp_path("zrun");
  const CommandResult z = run("evolve --config " + zealots + " --out " + zdir + " --quiet");
  EXPECT_EQ(z.code, 0) << z.err;
  std::ofstream(zealots) << "experiment:\n  name: z\n  evolving_side: opponent\n"
                            "  scenarios: [clump-vs-clump]\n"
                            "  fixed_controller: {front: "
                         << dir
                         << "/front.csv, member: 123456}\n"
                            "  placements: once\n"
                            "ga: {population: 4, generations: 2, crossover_probability: 0.9, "
                            "mutation_probability: 0.05}\n";
  expect_bad_input("evolve --config " + zealots + " --out " + temp_path("zrun2"),
                   "no member with id 123456");
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(zdir);
  std::filesystem::remove(zealots);
}

TEST(Cli, InterruptStopsAtAConsistentCheckpoint) {
  const std::string dir = temp_path("interrupted"), straight = temp_path("straight");
  const std::string generations = "40";
  std::vector<std::string> args = {MICRO3D_BINARY,  "evolve",    "--config", kQuick, "--out", dir,
                                   "--generations", generations, "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, MICRO3D_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  // Wait until a few generations are on disk, then press Ctrl-C.
  for (int k = 0; k < 200 && !std::filesystem::exists(dir + "/population/gen-002.csv"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  if (code == 0) GTEST_SKIP() << "the run finished before the interrupt arrived";
  EXPECT_EQ(code, 130);
  const CommandResult resumed = run("evolve --config " + kQuick + " --out " + dir +
                                    " --resume --generations " + generations + " --quiet");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  const CommandResult whole = run("evolve --config " + kQuick + " --out " + straight +
                                  " --generations " + generations + " --quiet");
  EXPECT_EQ(whole.code, 0) << whole.err;
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_EQ(slurp(dir + "/front.csv"), slurp(straight + "/front.csv"));
  EXPECT_FALSE(slurp(dir + "/front.csv").empty());
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(straight);
}

// An experiment file with the given scenarios, placement lines and GA keys.
void write_experiment(const std::string& path, const std::string& scenarios,
                      const std::string& placements, const std::string& mutation_key) {
  std::ofstream(path) << "experiment:\n  name: t\n  evolving_side: player\n  scenarios: ["
                      << scenarios << "]\n  fixed_controller: baseline\n"
                      << placements
                      << "ga: {population: 4, generations: 2, crossover_probability: 0.9, "
                      << mutation_key << ": 0.05}\n";
}

TEST(Cli, EvolveBadInput) {
  const std::string typo = temp_path("typo.yaml");
  const std::string once = "  placements: once\n";
  write_experiment(typo, "random", once, "mutaton_probability");
  expect_bad_input("evolve --config " + typo + " --out " + temp_path("x"),
                   "ga.mutaton_probability: unknown key (did you mean 'mutation_probability'?)");
  write_experiment(typo, "nowhere", once, "mutation_probability");
  expect_bad_input("evolve --config " + typo + " --out " + temp_path("x"),
                   "unknown scenario 'nowhere'");
  write_experiment(typo, "random", "  placements: shared\n", "mutation_probability");
  expect_bad_input("evolve --config " + typo + " --out " + temp_path("x"),
                   "missing key 'placement_seed'");
  write_experiment(typo, "random", once + "  placement_seed: 3\n", "mutation_probability");
  expect_bad_input("evolve --config " + typo + " --out " + temp_path("x"),
                   "experiment.placement_seed: only with placements: shared");
  expect_bad_input("evolve --config /no/such.yaml --out " + temp_path("x"),
                   "/no/such.yaml: cannot open");
  expect_bad_input("evolve --config " + kQuick + " --out " + typo, "not an empty directory");
  expect_bad_input("evolve --config " + kQuick + " --out " + temp_path("none") + " --resume",
                   "no run to resume");
  expect_bad_input("evolve --config " + kQuick + " --out " + temp_path("x") + " --threads 0",
                   "--threads");
  std::filesystem::remove(typo);
}

TEST(Cli, NoSubcommandIsBadInput) {
  const CommandResult r = run("");
  EXPECT_EQ(r.code, 2);
}

}  // namespace
