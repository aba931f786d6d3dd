#include "evolve/run_yaml.hpp"

#include "base/input_error.hpp"
#include "evolve/run_files.hpp"

namespace micro3d {

std::string run_yaml_text(const std::string& config, std::uint64_t seed, int generations,
                          const std::string& experiment_file, const std::string& config_dir) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "program" << YAML::Value << "micro3d " MICRO3D_VERSION;
  out << YAML::Key << "seed" << YAML::Value << seed;
  out << YAML::Key << "generations" << YAML::Value << generations;
  out << YAML::Key << "experiment_file" << YAML::Value << experiment_file;
  out << YAML::Key << "config_dir" << YAML::Value << config_dir;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n" + config;
}

std::string comparable_config(const YAML::Node& root, const std::string& path) {
  return comparable_config(root, path, kEvolutionBlocks);
}

std::string comparable_config(const YAML::Node& root, const std::string& path,
                              const std::vector<std::string>& blocks) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const std::string& key : blocks) {
    if (!root[key]) throw InputError(path + ": missing '" + key + "'");
    out << YAML::Key << key << YAML::Value << root[key];
  }
  out << YAML::EndMap;
  return out.c_str();
}

StoredRun read_stored_run(const std::string& path) {
  return read_stored_run(path, kEvolutionBlocks);
}

StoredRun read_stored_run(const std::string& path, const std::vector<std::string>& blocks) {
  try {
    const YAML::Node root = YAML::Load(read_file(path));
    const YAML::Node run = root["run"];
    StoredRun s;
    s.seed = run["seed"].as<std::uint64_t>();
    s.generations = run["generations"].as<int>();
    s.experiment_file = run["experiment_file"].as<std::string>();
    s.config_dir = run["config_dir"].as<std::string>();
    s.config = comparable_config(root, path, blocks);
    return s;
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": not a readable run.yaml: " + e.msg);
  }
}

}  // namespace micro3d
