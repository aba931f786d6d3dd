#pragma once
// Files as tests read and compare them: whole, and a run directory's files
// byte for byte but for the wall-clock seconds any two runs differ in.
#include <filesystem>
#include <map>
#include <set>
#include <string>

namespace micro3d::test {

std::string slurp(const std::filesystem::path& p);
void write_file(const std::filesystem::path& p, const std::string& text);

// A run directory's files by relative path, without the wall-clock seconds:
// the last column of a generations.csv whose header ends in ",seconds", and
// "seconds" in a checkpoint.json.
std::map<std::string, std::string> run_files(const std::filesystem::path& dir);

// Every file of `expected` is in `got` with the same bytes (`ignored`:
// relative paths left out of both), and `got` has no other.
void expect_same_run(const std::filesystem::path& expected, const std::filesystem::path& got,
                     const std::set<std::string>& ignored = {});

}  // namespace micro3d::test
