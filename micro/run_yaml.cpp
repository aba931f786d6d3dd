#include "micro/run_yaml.hpp"

#include "base/input_error.hpp"
#include "rundir/run_files.hpp"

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

namespace {

std::string scalar_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(absent)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

// Depth first, map keys in a's order then b's extra keys, sequence items by
// index: the first path where a and b disagree.
std::string difference_at(const YAML::Node& a, const YAML::Node& b, const std::string& path) {
  const std::string here = path.empty() ? "(top)" : path;
  if (a.IsMap() && b.IsMap()) {
    for (const auto& kv : a) {
      const std::string key = kv.first.Scalar();
      const std::string d = difference_at(kv.second, b[key], path.empty() ? key : path + "." + key);
      if (!d.empty()) return d;
    }
    for (const auto& kv : b) {
      const std::string key = kv.first.Scalar();
      if (!a[key])
        return (path.empty() ? key : path + "." + key) + ": (absent) against " +
               scalar_text(kv.second);
    }
    return "";
  }
  if (a.IsSequence() && b.IsSequence()) {
    if (a.size() != b.size())
      return here + ": " + std::to_string(a.size()) + " items against " + std::to_string(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string d = difference_at(a[i], b[i], path + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  const std::string ta = scalar_text(a), tb = scalar_text(b);
  return ta == tb && a.Type() == b.Type() ? "" : here + ": " + ta + " against " + tb;
}

}  // namespace

std::string first_yaml_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  const std::string d = difference_at(YAML::Load(a), YAML::Load(b), "");
  return d.empty() ? "(the same keys and values, written differently)" : d;
}

void require_same_run_config(const std::string& run_dir, const StoredRun& stored,
                             const std::string& config_yaml, const std::vector<std::string>& blocks,
                             const std::string& consequence) {
  const std::string now = comparable_config(YAML::Load(config_yaml), run_dir + "/run.yaml", blocks);
  if (now == stored.config) return;
  throw InputError(run_dir + ": the run was made with a different configuration (" +
                   first_yaml_difference(stored.config, now) + " now); " + consequence);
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
