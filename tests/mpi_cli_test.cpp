// micro3d under mpirun (issue 14), as a user runs it on one machine:
// `mpirun --oversubscribe -np 1/2/3 micro3d evolve|coevolve|evaluate|
// experiment paper` writes the same bytes as the plain process (fronts,
// populations, checkpoints and generation tables, the wall-clock seconds
// aside) for any rank count, thread count and packet size; a run resumes
// across rank counts; a worker killed with SIGKILL ends the job with a
// message naming its rank and a checkpoint that --resume completes to the
// same bytes; Ctrl-C on mpirun stops at a consistent checkpoint; and workers
// never read a configuration file (theirs point nowhere). ctest sets Open
// MPI's run-as-root variables for this test only (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"
#include "tests/tiny_configs.hpp"

namespace micro3d::test {
namespace {

namespace fs = std::filesystem;

const std::string kQuick = MICRO3D_TEST_CONFIG_DIR "/experiments/quick.yaml";
const std::string kCoQuick = MICRO3D_TEST_CONFIG_DIR "/experiments/coevolution-quick.yaml";

// `mpirun -np N micro3d ARGS`, with `env` (NAME=VALUE ...) exported to
// every rank.
std::string mpirun_command(int ranks, const std::string& args, const std::string& env = "") {
  std::string exports, line = "mpirun --oversubscribe -np " + std::to_string(ranks);
  std::istringstream vars(env);
  for (std::string v; vars >> v;) exports += v + " ", line += " -x " + v.substr(0, v.find('='));
  return exports + line + " " MICRO3D_BINARY " " + args;
}

CommandResult mpirun(int ranks, const std::string& args, const std::string& env = "") {
  return run_program("env", mpirun_command(ranks, args, env));
}

// A run resumed with more generations than it started with names the
// first count in its run.yaml (as without MPI): `started_shorter` leaves
// run.yaml out.
void expect_same_mpi_run(const std::string& expected, const std::string& got,
                         bool started_shorter = false) {
  expect_same_run(expected, got,
                  started_shorter ? std::set<std::string>{"run.yaml"} : std::set<std::string>{});
}

std::string evolve_args(const std::string& dir, int generations, const std::string& more = "") {
  return "evolve --config " + kQuick + " --out " + dir + " --seed 3 --quiet --generations " +
         std::to_string(generations) + " " + more;
}

// The straight plain run every MPI run is compared with.
const std::string& reference_run() {
  static const std::string dir = [] {
    const std::string d = temp_path("mpi_reference");
    const CommandResult r = run(evolve_args(d, 6, "--threads 2"));
    EXPECT_EQ(r.code, 0) << r.err;
    return d;
  }();
  return dir;
}

// The shared reference run goes when the tests are done.
struct RemoveReferenceRun : ::testing::Environment {
  void TearDown() override { fs::remove_all(temp_path("mpi_reference")); }
};
[[maybe_unused]] const auto* const kRemoveReferenceRun =
    ::testing::AddGlobalTestEnvironment(new RemoveReferenceRun);

TEST(MpiCli, EvolveWritesTheSameBytesForAnyRanksThreadsAndPackets) {
  struct Case {
    int ranks;
    std::string threads, env;
  };
  const std::vector<Case> cases = {{1, "--threads 2", ""},
                                   {2, "--threads 1", ""},
                                   {3, "--threads 2", ""},
                                   {3, "--threads 1", "MICRO3D_MPI_PACKET=1"},
                                   {2, "--threads 2", "MICRO3D_MPI_PACKET=5"}};
  for (const Case& c : cases) {
    const std::string dir = temp_path("mpi_evolve_" + std::to_string(c.ranks));
    const CommandResult r = mpirun(c.ranks, evolve_args(dir, 6, c.threads), c.env);
    ASSERT_EQ(r.code, 0) << c.ranks << " ranks " << c.env << "\n" << r.err;
    expect_same_mpi_run(reference_run(), dir);
    fs::remove_all(dir);
  }
}

TEST(MpiCli, ARunResumesAcrossRankCounts) {
  const std::string dir = temp_path("mpi_resume");
  CommandResult r = mpirun(3, evolve_args(dir, 2, "--threads 1"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(evolve_args(dir, 4, "--resume --threads 2"));  // no MPI at all
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(2, evolve_args(dir, 5, "--resume --threads 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(1, evolve_args(dir, 6, "--resume"));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_mpi_run(reference_run(), dir, /*started_shorter=*/true);
  fs::remove_all(dir);
}

// Workers rebuild everything from the texts rank 0 sends: theirs is a
// command line whose experiment file, configuration directory and
// MICRO3D_CONFIG_DIR do not exist (an MPMD launch), and the run is the same.
TEST(MpiCli, WorkersNeverReadConfigurationFiles) {
  const std::string dir = temp_path("mpi_mpmd");
  const std::string worker_args =
      "evolve --config /nonexistent/quick.yaml --out /nonexistent/run "
      "--config-dir /nonexistent --threads 1";
  const std::string line =
      "mpirun --oversubscribe -np 1 " MICRO3D_BINARY " " + evolve_args(dir, 6, "--threads 1") +
      " : -np 2 -x MICRO3D_CONFIG_DIR=/nonexistent " MICRO3D_BINARY " " + worker_args;
  const CommandResult r = run_program("env", line);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_mpi_run(reference_run(), dir);
  EXPECT_FALSE(fs::exists("/nonexistent"));
  fs::remove_all(dir);
}

// A job started in the background: mpirun's pid, its stderr in a file.
struct Job {
  pid_t pid = -1;
  std::string err_path;
};

Job start(const std::string& command, const std::string& name) {
  Job job;
  job.err_path = temp_path(name + ".err");
  job.pid = ::fork();
  if (job.pid == 0) {
    ::setpgid(0, 0);
    const std::string line = "exec " + command + " >/dev/null 2>" + job.err_path;
    ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return job;
}

int wait_for(const Job& job) {
  int status = 0;
  ::waitpid(job.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Waits until DIR/population/gen-NNN.csv exists for generation `g`.
bool wait_for_generation(const std::string& dir, int g, const Job& job) {
  char name[32];
  std::snprintf(name, sizeof name, "/population/gen-%03d.csv", g);
  for (int k = 0; k < 1200; ++k) {
    if (fs::exists(dir + name) && fs::exists(dir + "/checkpoint.json")) return true;
    if (::waitpid(job.pid, nullptr, WNOHANG) == job.pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// The pid of the process whose environment says it is rank `rank` of a
// job writing to `dir`.
pid_t rank_pid(int rank, const std::string& dir) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = slurp(e.path().string() + "/cmdline");
    if (cmdline.find(dir) == std::string::npos || cmdline.find("micro3d") == std::string::npos)
      continue;
    std::string env = slurp(e.path().string() + "/environ");
    for (char& c : env)
      if (c == '\0') c = '\n';
    if (("\n" + env + "\n").find("\n" + want + "\n") != std::string::npos) return std::stoi(pid);
  }
  return -1;
}

TEST(MpiCli, AKilledWorkerEndsTheJobNamingItsRankAndResumeCompletesTheRun) {
  const std::string dir = temp_path("mpi_killed");
  // Many generations, so that the job is still running when the worker dies.
  const Job job = start("env " + mpirun_command(3, evolve_args(dir, 400, "--threads 1")), "killed");
  ASSERT_TRUE(wait_for_generation(dir, 1, job)) << slurp(job.err_path);
  const pid_t worker = rank_pid(2, dir);
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGKILL);
  const int code = wait_for(job);
  const std::string err = slurp(job.err_path);
  EXPECT_NE(code, 0) << err;
  EXPECT_NE(err.find("rank 2"), std::string::npos) << err;
  // The checkpoint is whole and a plain --resume finishes the run as if
  // nothing had happened (to 6 generations, like the reference).
  const std::string straight = temp_path("mpi_killed_straight");
  std::ifstream counts(dir + "/generations.csv");
  std::string line, last;
  while (std::getline(counts, line)) last = line;
  const int done = std::stoi(last.substr(0, last.find(',')));
  ASSERT_GE(done, 1);
  const int total = std::max(6, done + 2);
  CommandResult r = run(evolve_args(straight, total, "--threads 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(2, evolve_args(dir, total, "--resume --threads 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_mpi_run(straight, dir, /*started_shorter=*/true);
  fs::remove_all(dir), fs::remove_all(straight), fs::remove(job.err_path);
}

TEST(MpiCli, CtrlCOnMpirunStopsAtAConsistentCheckpoint) {
  const std::string dir = temp_path("mpi_interrupted");
  const Job job =
      start("env " + mpirun_command(3, evolve_args(dir, 400, "--threads 1")), "interrupted");
  ASSERT_TRUE(wait_for_generation(dir, 1, job)) << slurp(job.err_path);
  ::kill(job.pid, SIGINT);  // what a terminal's Ctrl-C sends mpirun
  const int code = wait_for(job);
  const std::string err = slurp(job.err_path);
  // Rank 0 exits 130 with the usual message, which mpirun, shutting the job
  // down, forwards only now and then; mpirun itself reports 1 (Open MPI's
  // choice, docs/CLUSTER.md). What counts is the checkpoint.
  EXPECT_NE(code, 0) << err;
  if (err.find("micro3d: interrupted") != std::string::npos) {
    EXPECT_NE(err.find("interrupted; " + dir + " holds a consistent checkpoint"), std::string::npos)
        << err;
  }
  std::ifstream counts(dir + "/generations.csv");
  std::string line, last;
  while (std::getline(counts, line)) last = line;
  const int done = std::stoi(last.substr(0, last.find(',')));
  EXPECT_LT(done, 399);  // stopped long before the end
  const std::string straight = temp_path("mpi_interrupted_straight");
  const int total = std::max(6, done + 2);
  CommandResult r = run(evolve_args(straight, total, "--threads 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run(evolve_args(dir, total, "--resume --threads 2"));
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_mpi_run(straight, dir, /*started_shorter=*/true);
  fs::remove_all(dir), fs::remove_all(straight), fs::remove(job.err_path);
}

TEST(MpiCli, CoevolveWritesTheSameBytes) {
  const std::string plain = temp_path("mpi_co_plain"), ranks = temp_path("mpi_co_ranks");
  const std::string args = "coevolve --config " + kCoQuick + " --seed 4 --quiet --generations 3";
  CommandResult r = run(args + " --out " + plain + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(3, args + " --out " + ranks + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_mpi_run(plain, ranks);
  fs::remove_all(plain), fs::remove_all(ranks);
}

TEST(MpiCli, EvaluateWritesTheSameBytes) {
  const std::string plain = temp_path("mpi_eval_plain.csv"), ranks = temp_path("mpi_eval.csv");
  const std::string args = "evaluate --random 40 --seed 9 --scenarios random:5 --experiment " +
                           kQuick + " --json --csv ";
  const CommandResult a = run(args + plain + " --threads 2");
  ASSERT_EQ(a.code, 0) << a.err;
  const CommandResult b = mpirun(3, args + ranks + " --threads 1");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(slurp(plain), slurp(ranks));
  EXPECT_FALSE(slurp(plain).empty());
  fs::remove(plain), fs::remove(ranks);
}

// The paper's experiment at the quick scale (no videos): every run, front,
// union and statistic the same bytes (the replays and report name their
// directory, so they are left out).
TEST(MpiCli, ExperimentPaperWritesTheSameBytes) {
  const std::string plain = temp_path("mpi_xp_plain"), ranks = temp_path("mpi_xp_ranks");
  const std::string args = "experiment paper --scale quick --no-videos --quiet --out ";
  CommandResult r = run(args + plain + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(3, args + ranks + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* dir :
       {"fronts", "runs/vultures-seed-01", "runs/vultures-seed-02", "runs/zealots-seed-01"}) {
    auto a = run_files(plain + "/" + dir), b = run_files(ranks + "/" + dir);
    a.erase("run.yaml"), b.erase("run.yaml");  // names its experiment file's path
    EXPECT_FALSE(a.empty()) << dir;
    EXPECT_TRUE(a == b) << dir << " differs";
  }
  EXPECT_EQ(slurp(plain + "/stats/evaluations.json"), slurp(ranks + "/stats/evaluations.json"));
  fs::remove_all(plain), fs::remove_all(ranks);
}

// A sweep's cell under mpirun: its claims and statistics the same bytes as
// in one process (docs/SWEEP.md: every evaluation of a cell goes to the
// workers).
TEST(MpiCli, SweepCellWritesTheSameClaims) {
  const std::string design = temp_path("mpi_sweep_design.yaml");
  std::ofstream(design) << "sweep: {experiment: paper, scale: quick}\n"
                           "factors:\n"
                           "  targeting:\n"
                           "    levels:\n"
                           "      nearest:\n"
                           "      closest-ever:\n"
                           "        world.yaml: {weapons.targeting: closest-ever}\n"
                           "design: {kind: full}\n";
  const std::string plain = temp_path("mpi_sweep_plain"), ranks = temp_path("mpi_sweep_ranks");
  const std::string args = "sweep --quiet --cells 2 --design " + design + " --out ";
  CommandResult r = run(args + plain + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(3, args + ranks + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string cell = "/cells/cell-02/";
  const std::string a = slurp(plain + cell + "claims.json"),
                    b = slurp(ranks + cell + "claims.json");
  // All but the seconds it took.
  EXPECT_EQ(a.substr(0, a.find("\"seconds\"")), b.substr(0, b.find("\"seconds\"")));
  EXPECT_EQ(slurp(plain + cell + "run/stats/evaluations.json"),
            slurp(ranks + cell + "run/stats/evaluations.json"));
  EXPECT_EQ(slurp(plain + "/sweep.csv"), slurp(ranks + "/sweep.csv"));
  fs::remove_all(plain), fs::remove_all(ranks), fs::remove(design);
}

// The co-evolution experiment on a copy of configs/ whose quick scale runs
// in seconds (no videos): every co-evolution, reference run and measure,
// and the robustness table, the same bytes.
TEST(MpiCli, ExperimentCoevolutionWritesTheSameBytes) {
  const fs::path configs = tiny_coevolution_configs("mpi_xc_configs");
  const std::string plain = temp_path("mpi_xc_plain"), ranks = temp_path("mpi_xc_ranks");
  const std::string args =
      "experiment coevolution --scale quick --no-videos --quiet --config-dir " + configs.string() +
      " --out ";
  CommandResult r = run(args + plain + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  r = mpirun(3, args + ranks + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  int runs = 0;
  for (const auto& e : fs::directory_iterator(plain + "/runs")) {
    const std::string dir = "/runs/" + e.path().filename().string();
    auto a = run_files(plain + dir), b = run_files(ranks + dir);
    a.erase("run.yaml"), b.erase("run.yaml");  // names its experiment file's path
    EXPECT_FALSE(a.empty()) << dir;
    EXPECT_TRUE(a == b) << dir << " differs";
    ++runs;
  }
  EXPECT_EQ(runs, 6);  // two co-evolutions, the mixed one, three references
  EXPECT_EQ(slurp(plain + "/robustness.csv"), slurp(ranks + "/robustness.csv"));
  EXPECT_FALSE(slurp(plain + "/robustness.csv").empty());
  fs::remove_all(plain), fs::remove_all(ranks), fs::remove_all(configs);
}

}  // namespace
}  // namespace micro3d::test
