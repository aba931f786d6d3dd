// The base layer: atomic output files and the small text formats every
// module shares.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/atomic_file.hpp"
#include "base/text_formats.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("micro3d_base_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename());
    return out;
  }
};

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, AppearsOnlyWhenCommitted) {
  TempDir dir;
  const std::string path = dir.path / "out.csv";
  {
    AtomicFile f(path, ".csv");
    f.write("a,b\n");
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(f.temporary_path()));
    EXPECT_EQ(fs::path(f.temporary_path()).extension(), ".csv");
    f.write("1,2\n");
    f.commit();
  }
  EXPECT_EQ(contents(path), "a,b\n1,2\n");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, DestroyedUncommittedLeavesNothingAndKeepsTheOldFile) {
  TempDir dir;
  const std::string path = dir.path / "out.txt";
  write_file_atomically(path, "old");
  {
    AtomicFile f(path);
    f.write("half of the new");
  }
  EXPECT_EQ(contents(path), "old");
  EXPECT_EQ(dir.names(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, TwoWritersOfOnePathNeverShareATemporary) {
  TempDir dir;
  const std::string path = dir.path / "f";
  AtomicFile a(path), b(path);
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  a.write("a");
  b.write("b");
  a.commit();
  b.commit();
  EXPECT_EQ(contents(path), "b");
}

TEST(AtomicFile, ByNameAfterTheStreamIsReleased) {
  // As libavformat does: the temporary is written by name, then committed.
  TempDir dir;
  const std::string path = dir.path / "v.mp4";
  AtomicFile f(path, ".mp4");
  f.release_stream();
  EXPECT_EQ(f.stream(), nullptr);
  std::ofstream(f.temporary_path(), std::ios::binary) << "video";
  EXPECT_THROW(f.write("x"), IoError);
  f.commit();
  EXPECT_EQ(contents(path), "video");
}

// What a writer killed before commit() leaves (its destructor never ran):
// the temporaries its own names take, and only those, are found anywhere
// under a directory and removed.
TEST(AtomicFile, AbandonedTemporariesAreRemovedAndNothingElse) {
  TempDir dir;
  fs::create_directories(dir.path / "population");
  std::string kept_tmp, kept_mp4;
  {
    AtomicFile a((dir.path / "population" / "gen-0003.csv").string());
    AtomicFile b((dir.path / "reel.mp4").string(), ".mp4");
    kept_tmp = a.temporary_path(), kept_mp4 = b.temporary_path();
    // Copies stand in for what a killed writer leaves.
    fs::copy_file(a.temporary_path(), a.temporary_path() + "x");  // not a temporary's name
    fs::copy_file(a.temporary_path(), dir.path / "left.csv.tmp.41.7");
    fs::copy_file(b.temporary_path(), dir.path / "left.mp4.tmp.41.8.mp4");
  }
  write_file_atomically((dir.path / "front.csv").string(), "kept");
  write_file_atomically((dir.path / "notes.tmp.txt").string(), "kept");
  EXPECT_TRUE(is_temporary_name(fs::path(kept_tmp).filename().string()));
  EXPECT_TRUE(is_temporary_name(fs::path(kept_mp4).filename().string()));
  EXPECT_FALSE(is_temporary_name("notes.tmp.txt"));
  EXPECT_FALSE(is_temporary_name(".tmp.1.2"));
  EXPECT_FALSE(is_temporary_name("a.tmp.1.2.mp4.old"));
  EXPECT_EQ(remove_abandoned_temporaries(dir.path.string()), 2);
  std::vector<std::string> names = dir.names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"front.csv", "notes.tmp.txt", "population"}));
  EXPECT_EQ(fs::directory_iterator(dir.path / "population")->path().filename().string(),
            fs::path(kept_tmp + "x").filename().string());
  EXPECT_EQ(remove_abandoned_temporaries((dir.path / "missing").string()), 0);
}

TEST(AtomicFile, FailuresAreIoErrorsNamingThePathAndLeaveNothing) {
  TempDir dir;
  const std::string missing = dir.path / "no/such/dir/f";
  try {
    AtomicFile f(missing);
    FAIL() << "created in a missing directory";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  // The rename fails: a directory is in the way.
  fs::create_directories(dir.path / "busy/inside");
  const std::string busy = dir.path / "busy";
  AtomicFile f(busy);
  f.write("x");
  EXPECT_THROW(f.commit(), IoError);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"busy"});
}

TEST(ExactDecimal, ShortestRoundTripAndNamesTheNonFinite) {
  EXPECT_EQ(exact_decimal(0.1), "0.1");
  EXPECT_EQ(exact_decimal(1.0), "1");
  EXPECT_EQ(exact_decimal(-2.5e-300), "-2.5e-300");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(exact_decimal(third)), third);
  EXPECT_EQ(exact_decimal(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(exact_decimal(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(exact_decimal(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(FrameSize, DigitsXDigitsOnly) {
  const auto s = parse_frame_size("1280x720");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->width, 1280);
  EXPECT_EQ(s->height, 720);
  EXPECT_EQ(parse_frame_size("640X480")->width, 640);
  EXPECT_EQ(parse_frame_size("100000x100000")->width, 100000);  // ranges are the caller's
  for (const char* bad : {"", "x", "640", "640x", "x480", "-640x480", "640x480x2", " 640x480",
                          "640 x480", "6e2x480", "1234567890x1", "640x480 "})
    EXPECT_FALSE(parse_frame_size(bad)) << bad;
}

TEST(LowerExtension, LowerCasedWithTheDot) {
  EXPECT_EQ(lower_extension("out/Fig.SVG"), ".svg");
  EXPECT_EQ(lower_extension("a.tar.GZ"), ".gz");
  EXPECT_EQ(lower_extension("noext"), "");
}

}  // namespace
}  // namespace micro3d
