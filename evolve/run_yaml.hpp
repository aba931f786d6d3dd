#pragma once
// DIR/run.yaml of an evolution run: the `run` block (program, seed,
// generations, where the experiment and configs came from) above the
// effective configuration (experiment_setup.hpp). `evolve --resume` and
// `record` read it back.
#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace micro3d {

std::string run_yaml_text(const std::string& config, std::uint64_t seed, int generations,
                          const std::string& experiment_file, const std::string& config_dir);

// The configuration blocks of an evolution run.yaml.
inline const std::vector<std::string> kEvolutionBlocks = {"experiment", "ga", "simulator"};

struct StoredRun {
  std::uint64_t seed = 0;
  int generations = 0;
  std::string experiment_file, config_dir;
  std::string config;  // everything but the `run` block, in comparable_config's form
};

// Throws InputError naming `path` for a missing or malformed run.yaml.
// `blocks`: the configuration's top-level keys (an evolution run's by
// default; a co-evolution's are kCoevolutionBlocks).
StoredRun read_stored_run(const std::string& path);
StoredRun read_stored_run(const std::string& path, const std::vector<std::string>& blocks);

// The `experiment`, `ga` and `simulator` blocks (or `blocks`) of a run.yaml
// text, re-emitted in one canonical form so that two texts can be compared.
std::string comparable_config(const YAML::Node& root, const std::string& path);
std::string comparable_config(const YAML::Node& root, const std::string& path,
                              const std::vector<std::string>& blocks);

}  // namespace micro3d
