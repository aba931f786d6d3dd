// micro3d evaluate as a user runs it: it reproduces a run's objectives bit
// for bit, its random chromosomes are a run's initial population, its
// results never depend on the thread count, --json summarises the --csv
// rows, and bad input is one line with exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

namespace {

using namespace micro3d::test;
namespace fs = std::filesystem;

const std::string kConfigs = MICRO3D_TEST_CONFIG_DIR;
const std::string kQuick = kConfigs + "/experiments/quick.yaml";

struct Row {
  std::string first;                              // the first column: id or index
  std::string chromosome, damage_done, survival;  // the numbers as written
};

// The rows of a CSV file with a chromosome column and the two objectives,
// as text: two files agree bit for bit when their shortest decimals do.
std::vector<Row> rows(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < header.size(); ++k) column[header[k]] = k;
  std::vector<Row> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream c(line); std::getline(c, line, ',');) cells.push_back(line);
    out.push_back({cells.at(0), cells.at(column.at("chromosome")),
                   cells.at(column.at("damage_done")), cells.at(column.at("survival"))});
  }
  return out;
}

// A quick run of `generations` generations in a fresh directory.
std::string quick_run(const std::string& name, int generations, int seed) {
  const std::string dir = temp_path(name);
  const CommandResult r =
      run("evolve --config " + kQuick + " --out " + dir + " --quiet --seed " +
          std::to_string(seed) + " --generations " + std::to_string(generations));
  EXPECT_EQ(r.code, 0) << r.err;
  return dir;
}

void expect_same_objectives(const std::vector<Row>& expected, const std::vector<Row>& got) {
  ASSERT_EQ(expected.size(), got.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(got[k].chromosome, expected[k].chromosome) << k;
    EXPECT_EQ(got[k].damage_done, expected[k].damage_done) << k;
    EXPECT_EQ(got[k].survival, expected[k].survival) << k;
  }
}

TEST(EvaluateCli, FrontReproducesTheRunsObjectivesExactly) {
  const std::string run_dir = quick_run("eval-run", 3, 3);
  const std::vector<Row> front = rows(run_dir + "/front.csv");
  ASSERT_FALSE(front.empty());
  // The run directory (its own experiment and placements) and the front
  // file with the experiment named, on one thread and on several.
  const std::string csv = temp_path("eval-front.csv");
  for (const std::string& args :
       {"--front " + run_dir + " --threads 1",
        "--front " + run_dir + "/front.csv --experiment " + kQuick + " --threads 3"}) {
    const CommandResult r = run("evaluate " + args + " --scenarios training --csv " + csv);
    ASSERT_EQ(r.code, 0) << args << "\n" << r.err;
    expect_same_objectives(front, rows(csv));
  }
  // --random N --seed S draws run seed S's initial population.
  const CommandResult r = run("evaluate --random 16 --seed 3 --scenarios training --experiment " +
                              kQuick + " --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, Row> by_chromosome;
  for (const Row& row : rows(csv)) by_chromosome[row.chromosome] = row;
  const std::vector<Row> gen0 = rows(run_dir + "/population/gen-000.csv");
  ASSERT_EQ(gen0.size(), 16u);
  for (const Row& row : gen0) {
    ASSERT_EQ(by_chromosome.count(row.chromosome), 1u);
    EXPECT_EQ(by_chromosome[row.chromosome].damage_done, row.damage_done);
    EXPECT_EQ(by_chromosome[row.chromosome].survival, row.survival);
  }
  fs::remove_all(run_dir);
  fs::remove(csv);
}

TEST(EvaluateCli, RandomIsDeterministicAndThreadIndependentAndJsonSummarisesTheRows) {
  const std::string base = "evaluate --random 6 --scenarios random:2 --experiment " + kQuick;
  const std::string a = temp_path("eval-a.csv"), b = temp_path("eval-b.csv"),
                    c = temp_path("eval-c.csv");
  ASSERT_EQ(run(base + " --seed 5 --threads 1 --csv " + a).code, 0);
  ASSERT_EQ(run(base + " --seed 5 --threads 2 --csv " + b).code, 0);
  ASSERT_EQ(run(base + " --seed 6 --threads 2 --csv " + c).code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a), slurp(c));
  EXPECT_EQ(rows(a).size(), 6u);
  EXPECT_EQ(slurp(a).substr(0, 38), "index,chromosome,damage_done,survival\n");

  const CommandResult json = run(base + " --seed 5 --json");
  ASSERT_EQ(json.code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j.size(), 3u);
  EXPECT_EQ(j["count"], 6);
  const std::vector<Row> r = rows(a);
  const char* names[] = {"damage_done", "survival"};
  for (int k = 0; k < 2; ++k) {
    double sum = 0, squares = 0;
    for (const Row& row : r) sum += std::stod(k == 0 ? row.damage_done : row.survival);
    const double mean = sum / r.size();
    for (const Row& row : r)
      squares += std::pow(std::stod(k == 0 ? row.damage_done : row.survival) - mean, 2);
    EXPECT_EQ(j[names[k]].size(), 2u);
    EXPECT_DOUBLE_EQ(j[names[k]]["mean"].get<double>(), mean) << names[k];
    EXPECT_DOUBLE_EQ(j[names[k]]["std"].get<double>(), std::sqrt(squares / (r.size() - 1)))
        << names[k];
  }
  const CommandResult text = run(base + " --seed 5");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("6 chromosomes"), std::string::npos) << text.out;
  for (const auto& f : {a, b, c}) fs::remove(f);
}

TEST(EvaluateCli, OpponentFilesAreReadAsTheExperimentReadsThem) {
  const std::string base = "evaluate --random 3 --seed 2 --scenarios random:1 --json --experiment ";
  // The baseline's parameter file is the baseline.
  const CommandResult fixed = run(base + kQuick);
  const CommandResult params = run(base + kQuick + " --opponent " + kConfigs + "/baseline.yaml");
  ASSERT_EQ(fixed.code, 0) << fixed.err;
  EXPECT_EQ(params.out, fixed.out);
  // A front member named by id equals its chromosome in a parameter file.
  const std::string run_dir = quick_run("eval-opponent", 2, 4);
  const Row member = rows(run_dir + "/front.csv").front();
  const std::string file = temp_path("opponent.yaml");
  std::ofstream(file) << "chromosome: " << member.chromosome << "\n";
  const CommandResult by_file = run(base + kQuick + " --opponent " + file);
  const CommandResult by_member =
      run(base + kQuick + " --opponent " + run_dir + " --opponent-member " + member.first);
  ASSERT_EQ(by_file.code, 0) << by_file.err;
  EXPECT_EQ(by_member.out, by_file.out) << by_member.err;
  EXPECT_NE(by_file.out, fixed.out);
  fs::remove_all(run_dir);
  fs::remove(file);
}

TEST(EvaluateCli, BadInputIsOneLineAndExitTwo) {
  const std::string file = temp_path("chromosomes.txt");
  std::ofstream(file) << "# two good lines, then a short one\n"
                      << std::string(226, '0') << "\n\n"
                      << std::string(226, '1') << "  # trailing comment\n"
                      << std::string(20, '1') << "\n";
  expect_bad_input("evaluate --chromosomes " + file + " --scenarios training", file + ":5:");
  std::ofstream(file) << std::string(225, '0') << "2\n";
  expect_bad_input("evaluate --chromosomes " + file + " --scenarios training",
                   file + ":1: chromosome: character 226");
  expect_bad_input("evaluate --scenarios training", "one of --chromosomes, --front or --random");
  expect_bad_input("evaluate --random 2 --front x --scenarios training", "one of");
  // random:N takes N from 1 to 999999, digits only.
  for (const char* bad : {"random:0", "random:", "random:-3", "random:+3", "random:2x",
                          "random:1000000", "random: 2", "Random:2", "random:2.0"})
    expect_bad_input(std::string("evaluate --random 2 --scenarios '") + bad + "'",
                     std::string("--scenarios '") + bad + "'");
  expect_bad_input("evaluate --random 2 --scenarios somewhere", "expected training or random:N");
  expect_bad_input("evaluate --random 2", "--scenarios");
  expect_bad_input("evaluate --random 2 --scenarios training --opponent /no/such.yaml",
                   "/no/such.yaml");
  expect_bad_input("evaluate --random 2 --scenarios training --opponent-member 3",
                   "--opponent-member needs --opponent");
  expect_bad_input("evaluate --front /no/such/front.csv --scenarios training", "/no/such");
  expect_bad_input("evaluate --random 2 --scenarios training --csv /no/such/dir/x.csv",
                   "/no/such/dir");
  expect_bad_input("evaluate --random 0 --scenarios training", "--random");
  fs::remove(file);
}

}  // namespace
