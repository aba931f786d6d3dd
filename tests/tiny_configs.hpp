#pragma once
// Copies of configs/ whose experiments run in seconds, for the tests that
// run whole experiments (experiment coevolution, the galleries): the
// project's world, units, scenarios, baseline and experiment files, plus
// tiny evolution and co-evolution files each test points a scale at.
#include <filesystem>
#include <string>

namespace micro3d::test {

// A fresh copy of configs/ (world, units, scenarios, baseline,
// experiments/) in the temporary directory `name`.
std::filesystem::path copy_configs(const std::string& name);

// An evolution of population 4 for 2 generations against the baseline, on
// `scenarios` (a YAML list's inside: "clump-vs-clump, vulture-cloud").
std::string tiny_experiment_yaml(const std::string& name, const std::string& scenarios,
                                 int tick_limit);

// A co-evolution of populations 4 for 3 generations, one sampled opponent
// and a hall of fame of one, ticks limited to 120.
std::string tiny_coevolution_yaml(const std::string& name, const std::string& scenarios);

// copy_configs(name) whose `experiment coevolution --scale quick` runs in
// seconds: two co-evolutions of three generations on clump-vs-clump and
// vulture-cloud, a mixed one on mixed-clumps, the one-sided references,
// measures every generation and a reel of every second.
std::filesystem::path tiny_coevolution_configs(const std::string& name);

// `settings` (an experiment file's text) with everything from `marker`
// ("    quick:", the last scale) on replaced by `scale`.
std::string replace_scale(const std::string& settings, const std::string& marker,
                          const std::string& scale);

}  // namespace micro3d::test
