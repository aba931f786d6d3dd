#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace micro3d::test {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::map<std::string, std::string> run_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  const std::regex seconds("\"seconds\": *[-+0-9.eE]+");
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    std::string text = slurp(e.path());
    if (e.path().filename() == "checkpoint.json") text = std::regex_replace(text, seconds, "");
    if (e.path().filename() == "generations.csv" &&
        text.substr(0, text.find('\n')).ends_with(",seconds")) {
      std::string kept, line;
      std::istringstream in(text);
      while (std::getline(in, line)) kept += line.substr(0, line.rfind(',')) + "\n";
      text = kept;
    }
    files[rel] = text;
  }
  return files;
}

void expect_same_run(const fs::path& expected, const fs::path& got,
                     const std::set<std::string>& ignored) {
  auto a = run_files(expected), b = run_files(got);
  for (const std::string& name : ignored) a.erase(name), b.erase(name);
  EXPECT_EQ(a.size(), b.size()) << got;
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << got << ": " << name;
    EXPECT_TRUE(text == b.at(name)) << got << ": " << name << " differs";
  }
}

}  // namespace micro3d::test
