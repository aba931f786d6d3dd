#include "report/objective_stats.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "base/input_error.hpp"

namespace micro3d::report {
namespace {

constexpr const char* kNames[2] = {"damage_done", "survival"};

}  // namespace

ObjectiveStats summarise_objectives(const std::vector<double>& values) {
  ObjectiveStats s;
  const std::size_t n = values.size() / 2;
  s.count = static_cast<int>(n);
  if (n == 0) return s;
  for (int k = 0; k < 2; ++k) {
    double sum = 0;
    for (std::size_t g = 0; g < n; ++g) sum += values[2 * g + k];
    s.mean[k] = sum / n;
    double squares = 0;
    for (std::size_t g = 0; g < n; ++g)
      squares += (values[2 * g + k] - s.mean[k]) * (values[2 * g + k] - s.mean[k]);
    s.std[k] = n > 1 ? std::sqrt(squares / (n - 1)) : 0;
  }
  return s;
}

nlohmann::json objective_stats_json(const ObjectiveStats& s) {
  nlohmann::json j = {{"count", s.count}};
  for (int k = 0; k < 2; ++k) j[kNames[k]] = {{"mean", s.mean[k]}, {"std", s.std[k]}};
  return j;
}

ObjectiveStats read_objective_stats(const std::string& json_path, const std::string& key) {
  std::ifstream in(json_path, std::ios::binary);
  if (!in) throw InputError(json_path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  ObjectiveStats s;
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str()).at(key);
    s.count = j.at("count").get<int>();
    for (int k = 0; k < 2; ++k) {
      s.mean[k] = j.at(kNames[k]).at("mean").get<double>();
      s.std[k] = j.at(kNames[k]).at("std").get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path + ": '" + key + "': " + e.what());
  }
  return s;
}

}  // namespace micro3d::report
