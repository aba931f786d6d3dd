// The run directory's one reader and writer (rundir/run_directory.hpp): the
// population CSV read back exactly, its rules on inf and NaN, messages that
// name the file and line, gen-NNN.csv names, and the non-dominated set.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "base/input_error.hpp"
#include "rundir/progress.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

class RunDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("micro3d_run_directory_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "population");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // The message reading `text` gives, or "no error".
  std::string error_of(const std::string& text) {
    const std::string path = write("f.csv", text);
    try {
      read_population_csv(path, {"damage_done", "survival"});
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string file() const { return (dir_ / "f.csv").string(); }

  fs::path dir_;
};

const std::string kHeader = "id,rank,crowding,damage_done,survival,chromosome\n";

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST_F(RunDirectory, PopulationCsvReadsBackExactly) {
  Individual a;
  a.id = 7;
  a.rank = 2;
  a.crowding = std::numeric_limits<double>::infinity();
  a.objectives = {0.1 + 0.2, 1.0 / 3};
  a.genome = {1, 0, 1};
  Individual b = a;
  b.id = 8;
  b.crowding = 0.125;
  b.objectives = {0, 1};
  const std::string path = write("p.csv", population_csv({a, b}, {"a", "b"}));
  const auto back = read_population_csv(path, {"a", "b"});
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const Individual& x = k == 0 ? a : b;
    EXPECT_EQ(back[k].id, x.id);
    EXPECT_EQ(back[k].rank, x.rank);
    EXPECT_EQ(back[k].crowding, x.crowding);
    EXPECT_EQ(back[k].objectives, x.objectives);
    EXPECT_EQ(back[k].genome, x.genome);
  }
  EXPECT_EQ(population_csv(back, {"a", "b"}), population_csv({a, b}, {"a", "b"}));
}

// The boundary members of a front have an infinite crowding distance, which
// the writer spells "inf"; an objective is a fraction, never infinite.
TEST_F(RunDirectory, InfIsACrowdingDistanceButNotAnObjective) {
  EXPECT_EQ(error_of(kHeader + "1,0,inf,0.5,0.5,01\n"), "no error");
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,inf,inf,0.5,01\n"),
                          file() + ":2: damage_done 'inf' is not a finite number"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,inf,0.5,-inf,01\n"),
                          file() + ":2: survival '-inf' is not a finite number"));
  EXPECT_TRUE(
      starts_with(error_of(kHeader + "1,0,inf,nan,0.5,01\n"), file() + ":2: damage_done 'nan'"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,nan,0.5,0.5,01\n"), file() + ":2: crowding"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,-1,0.5,0.5,01\n"), file() + ":2: crowding"));
}

TEST_F(RunDirectory, MalformedCsvNamesFileAndLine) {
  EXPECT_TRUE(starts_with(error_of(""), file() + ":1: empty file"));
  EXPECT_TRUE(starts_with(error_of("id,rank\n"), file() + ":1: no column 'crowding'"));
  EXPECT_TRUE(starts_with(error_of("id,rank,crowding,survival,damage_done,chromosome\n"),
                          file() + ":1: expected the header"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,inf,0.5,0.5,0101\n2,0,1,x,0.5,0101\n"),
                          file() + ":3: damage_done 'x' is not a finite number"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,inf,0.5,0.5\n"),
                          file() + ":2: 5 fields, the header has 6"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "x,0,inf,0.5,0.5,01\n"), file() + ":2: id 'x'"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,-1,inf,0.5,0.5,01\n"), file() + ":2: rank '-1'"));
  EXPECT_TRUE(starts_with(error_of(kHeader + "1,0,inf,0.5,0.5,01a1\n"),
                          file() + ":2: chromosome: not a 0/1 string"));
  // Blank lines and Windows line ends are harmless.
  EXPECT_EQ(error_of(kHeader + "1,0,inf,0.5,0.5,01\r\n\n2,0,0,0.25,0.75,10\n"), "no error");
  EXPECT_TRUE(starts_with(error_of("x"), file() + ":1: no column 'id'"));
  EXPECT_THROW(read_population_csv((dir_ / "none.csv").string(), {"a"}), InputError);
}

TEST_F(RunDirectory, GenerationFilesAreGenNnnCsvOnly) {
  EXPECT_EQ(generation_file_name(7), "population/gen-007.csv");
  EXPECT_EQ(generation_file_name(1234), "population/gen-1234.csv");
  int g = -1;
  EXPECT_TRUE(generation_of_file_name("gen-074.csv", g));
  EXPECT_EQ(g, 74);
  for (const char* name : {"gen-.csv", "gen-7a.csv", "gen-007.csv.tmp.1", "gen-0000000001.csv",
                           "notes.txt", "gen-007.CSV"})
    EXPECT_FALSE(generation_of_file_name(name, g)) << name;
  for (int k : {0, 2, 10}) write(generation_file_name(k), kHeader);
  write("population/gen-x.csv", kHeader);
  const auto files = generation_files(dir_.string());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files.rbegin()->first, 10);
  EXPECT_EQ(files.rbegin()->second, (dir_ / generation_file_name(10)).string());
  EXPECT_THROW(generation_files((dir_ / "nowhere").string()), InputError);
}

Individual member(std::uint64_t id, double d, double s) {
  Individual i;
  i.id = id;
  i.objectives = {d, s};
  return i;
}

TEST(NondominatedSet, KeepsEachVectorOnceSortedAndDropsNaN) {
  const std::vector<Individual> u{member(1, 0.5, 0.5), member(2, NAN, 1.0),  member(3, 0.5, 0.5),
                                  member(4, 0.5, 0.3), member(5, 0.2, 0.8),  member(6, 0.6, 0.8),
                                  member(7, 0.9, 0.1), member(8, 0.0, 0.95), member(9, 0.9, 0.1)};
  std::vector<std::uint64_t> ids;
  for (const auto& i : nondominated_set(u)) ids.push_back(i.id);
  // (0.5, 0.3) and (0.5, 0.5) are dominated by (0.6, 0.8), as is (0.2, 0.8);
  // (0.9, 0.1) appears once, as its first member; the NaN member is left out.
  EXPECT_EQ(ids, (std::vector<std::uint64_t>{8, 6, 7}));
  EXPECT_TRUE(nondominated_set({}).empty());
}

// The lines written to `log`, which is closed.
std::vector<std::string> lines_written(std::FILE* log) {
  std::rewind(log);
  std::vector<std::string> lines;
  char line[256];
  while (std::fgets(line, sizeof line, log)) lines.emplace_back(line);
  std::fclose(log);
  return lines;
}

// In a log (not a terminal), a line as each tenth of the chromosomes is
// passed and none between; nothing at all while the work is young.
TEST(EvaluationProgress, ALogGetsALineAtEachTenth) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  EvaluationProgress progress("statistics: P0", 20, 0, log, 0);
  for (std::size_t done = 1; done <= 20; ++done) progress.update(done);
  progress.finish();
  EvaluationProgress young("young", 20, 0, log, 3600);
  for (std::size_t done = 1; done <= 20; ++done) young.update(done);
  const std::vector<std::string> lines = lines_written(log);
  ASSERT_EQ(lines.size(), 10u);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string head = "statistics: P0: " + std::to_string(2 * (k + 1)) + "/20 chromosomes, ";
    EXPECT_EQ(lines[k].rfind(head, 0), 0u) << lines[k];
    EXPECT_NE(lines[k].find(" left "), std::string::npos) << lines[k];
  }
}

// A resumed evaluation's lines pick up at the tenth after what was done
// before it.
TEST(EvaluationProgress, AResumedEvaluationStartsAtTheNextTenth) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  EvaluationProgress progress("resumed", 20, 10, log, 0);
  for (std::size_t done = 11; done <= 20; ++done) progress.update(done);
  const std::vector<std::string> lines = lines_written(log);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("resumed: 12/20 chromosomes, ", 0), 0u) << lines[0];
}

}  // namespace
}  // namespace micro3d
