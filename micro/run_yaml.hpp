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

// The one check that a run directory holds a run of this configuration
// (evolve --resume, record, coevolve-measures, the experiments' stages):
// throws InputError "RUN_DIR: the run was made with a different
// configuration (KEY: STORED in the run, NOW now); CONSEQUENCE" naming the
// first key path that differs, when `config_yaml` (a run.yaml text or its
// configuration part) differs from what `stored` was made with.
void require_same_run_config(const std::string& run_dir, const StoredRun& stored,
                             const std::string& config_yaml, const std::vector<std::string>& blocks,
                             const std::string& consequence);

// The first key path at which two YAML texts differ ("simulator.units.
// FVulture.hp: 80 against 40"); empty when they are the same.
std::string first_yaml_difference(const std::string& a, const std::string& b);

}  // namespace micro3d
