#pragma once
// Mean and standard deviation of the two objectives over a set of evaluated
// chromosomes, and their form in DIR/stats/evaluations.json
// (docs/EXPERIMENT.md): written by the experiment, read by the figures.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace micro3d::report {

struct ObjectiveStats {
  int count = 0;
  double mean[2] = {0, 0};
  double std[2] = {0, 0};  // sample standard deviation (n - 1); 0 for one value
};

// `values` holds (damage done, survival) of each chromosome in turn.
ObjectiveStats summarise_objectives(const std::vector<double>& values);

// {"count": n, "damage_done": {"mean": .., "std": ..}, "survival": {..}}
nlohmann::json objective_stats_json(const ObjectiveStats& s);

// The entry `key` of the JSON file at `json_path`; InputError naming the file
// and the key when it is missing or malformed.
ObjectiveStats read_objective_stats(const std::string& json_path, const std::string& key);

}  // namespace micro3d::report
