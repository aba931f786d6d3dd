#include "report/front_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "base/input_error.hpp"

namespace micro3d::report {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& message) {
  throw InputError(file + ":" + std::to_string(line) + ": " + message);
}

double parse_double(const std::string& text, const std::string& file, int line,
                    const std::string& column) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  // Objectives are fractions in [0, 1]; "inf" or "nan" there is corruption,
  // not a value to plot.
  if (text.empty() || end != begin + text.size() || !std::isfinite(v))
    fail(file, line, column + " '" + text + "' is not a finite number");
  return v;
}

int parse_int(const std::string& text, const std::string& file, int line,
              const std::string& column) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(begin, &end, 10);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || v < 0 ||
      v > std::numeric_limits<int>::max())
    fail(file, line, column + " '" + text + "' is not a whole number >= 0");
  return static_cast<int>(v);
}

// gen-NNN.csv with NNN all digits; anything else in population/ is not ours.
bool generation_of(const std::string& name, int& generation) {
  constexpr std::string_view kPrefix = "gen-", kSuffix = ".csv";
  if (name.size() <= kPrefix.size() + kSuffix.size() || name.rfind(kPrefix, 0) != 0 ||
      name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
    return false;
  const std::string digits =
      name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  generation = std::stoi(digits);
  return true;
}

std::map<int, fs::path> generation_files(const std::string& run_dir) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) throw InputError(run_dir + ": no such run directory");
  const fs::path population = fs::path(run_dir) / "population";
  if (!fs::is_directory(population, ec))
    throw InputError(population.string() + ": no such directory (is " + run_dir +
                     " a run directory of micro3d evolve?)");
  std::map<int, fs::path> files;
  fs::directory_iterator it(population, ec), end;
  if (ec) throw InputError(population.string() + ": cannot list: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(population.string() + ": cannot list: " + ec.message());
    int g = 0;
    if (it->is_regular_file(ec) && generation_of(it->path().filename().string(), g))
      files.emplace(g, it->path());
  }
  if (files.empty()) throw InputError(population.string() + ": no gen-NNN.csv files");
  return files;
}

}  // namespace

std::vector<Point> read_objectives(const std::string& csv_path, int rank) {
  std::ifstream in(csv_path, std::ios::binary);
  if (!in) throw InputError(csv_path + ": cannot open: " + std::strerror(errno));
  std::string line;
  int line_no = 1;
  if (!std::getline(in, line)) fail(csv_path, 1, "empty file (expected a header line)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) fail(csv_path, 1, "no column '" + name + "' in the header");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t rank_col = column("rank"), damage_col = column("damage_done"),
                    survival_col = column("survival");

  std::vector<Point> points;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;  // a trailing blank line is harmless
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size())
      fail(csv_path, line_no,
           std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(header.size()));
    const int r = parse_int(fields[rank_col], csv_path, line_no, "rank");
    const double damage = parse_double(fields[damage_col], csv_path, line_no, "damage_done");
    const double survival = parse_double(fields[survival_col], csv_path, line_no, "survival");
    if (rank < 0 || r == rank) points.emplace_back(damage, survival);
  }
  if (in.bad()) throw InputError(csv_path + ": cannot read: " + std::strerror(errno));
  return points;
}

std::vector<int> generations(const std::string& run_dir) {
  std::vector<int> out;
  for (const auto& [g, path] : generation_files(run_dir)) out.push_back(g);
  return out;
}

int last_generation(const std::string& run_dir) {
  return generation_files(run_dir).rbegin()->first;
}

std::vector<Point> front_of_generation(const std::string& run_dir, int generation) {
  const std::map<int, fs::path> files = generation_files(run_dir);
  const auto it = files.find(generation);
  if (it == files.end()) {
    char name[32];
    std::snprintf(name, sizeof name, "gen-%03d.csv", generation);
    throw InputError((fs::path(run_dir) / "population" / name).string() +
                     ": no such file (generations " + std::to_string(files.begin()->first) + ".." +
                     std::to_string(files.rbegin()->first) + " are present)");
  }
  std::vector<Point> front = read_objectives(it->second.string(), 0);
  std::sort(front.begin(), front.end(), [](const Point& a, const Point& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  });
  return front;
}

std::vector<Point> nondominated(std::vector<Point> points) {
  std::erase_if(points, [](const Point& p) { return std::isnan(p.first) || std::isnan(p.second); });
  // Best first objective first: a point is then dominated exactly when an
  // earlier one has at least its second objective.
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  });
  std::vector<Point> front;
  for (const Point& p : points)
    if (front.empty() || p.second > front.back().second) front.push_back(p);
  std::reverse(front.begin(), front.end());
  return front;
}

}  // namespace micro3d::report
