#include "report/front_files.hpp"

#include <algorithm>
#include <filesystem>

#include "base/input_error.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d::report {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kObjectives = {"damage_done", "survival"};

std::vector<Point> points_of(const std::vector<Individual>& rows) {
  std::vector<Point> points;
  for (const Individual& r : rows) points.emplace_back(r.objectives[0], r.objectives[1]);
  return points;
}

}  // namespace

std::vector<Point> read_objectives(const std::string& csv_path, int rank) {
  std::vector<Individual> rows = read_population_csv(csv_path, kObjectives);
  if (rank >= 0) std::erase_if(rows, [rank](const Individual& r) { return r.rank != rank; });
  return points_of(rows);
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
  const std::map<int, std::string> files = generation_files(run_dir);
  const auto it = files.find(generation);
  if (it == files.end())
    throw InputError((fs::path(run_dir) / generation_file_name(generation)).string() +
                     ": no such file (generations " + std::to_string(files.begin()->first) + ".." +
                     std::to_string(files.rbegin()->first) + " are present)");
  std::vector<Point> front = read_objectives(it->second, 0);
  std::sort(front.begin(), front.end(), [](const Point& a, const Point& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  });
  return front;
}

std::vector<Point> nondominated(const std::vector<Point>& points) {
  std::vector<Individual> rows(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    rows[k].objectives = {points[k].first, points[k].second};
  return points_of(nondominated_set(rows));
}

}  // namespace micro3d::report
