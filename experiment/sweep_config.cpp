#include "experiment/sweep_config.hpp"

#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"

namespace micro3d {
namespace {

bool is_number(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Sets the node at path[i..] below `node` to `value`. Nodes are passed by
// value: yaml-cpp's assignment rebinds a handle's contents, so walking with
// one reassigned handle would overwrite the tree on the way down.
void set_at(YAML::Node node, const ConfigEdit& e, std::size_t i) {
  const std::string& key = e.path[i];
  const bool last = i + 1 == e.path.size();
  auto missing = [&] {
    std::string path;
    for (std::size_t k = 0; k <= i; ++k) path += (k ? "." : "") + e.path[k];
    return InputError(e.where + ": " + e.file + " has no key '" + path + "'");
  };
  if (node.IsSequence()) {
    if (!is_number(key) || std::stoul(key) >= node.size()) throw missing();
    const std::size_t index = std::stoul(key);
    if (last)
      node[index] = YAML::Clone(e.value);
    else
      set_at(node[index], e, i + 1);
    return;
  }
  if (!node.IsMap()) throw missing();
  if (last) {
    // The last key may be new (a key the loaders read but this file leaves
    // out, e.g. a group's heading) or null, which removes it (a clump's
    // radius when it becomes a cube); the loaders reject a misspelt one
    // when every cell's configuration is checked, before any cell runs.
    if (e.value.IsNull()) {
      if (!node[key]) throw missing();
      node.remove(key);
    } else {
      node[key] = YAML::Clone(e.value);
    }
    return;
  }
  if (!node[key]) throw missing();
  set_at(node[key], e, i + 1);
}

}  // namespace

void apply_config_edits(ConfigFiles& files, const std::vector<ConfigEdit>& edits) {
  // Edits of one file are applied to one parsed tree, then written once.
  std::map<std::string, YAML::Node> trees;
  for (const ConfigEdit& e : edits) {
    const auto f = files.find(e.file);
    if (f == files.end())
      throw InputError(e.where + ": the configuration has no file '" + e.file + "'");
    if (!trees.count(e.file)) trees[e.file] = parse_yaml(e.file, f->second);
    set_at(trees[e.file], e, 0);
  }
  for (auto& [file, tree] : trees) {
    YAML::Emitter out;
    out << tree;
    files[file] = std::string(out.c_str()) + "\n";
  }
}

ConfigFiles cell_config(const SweepDesign& design, int cell, const ConfigFiles& base) {
  ConfigFiles files = base;
  std::vector<ConfigEdit> edits;
  // Which factor set each key (or a key above it): two factors that set the
  // same node would make the result depend on their order in the file.
  std::map<std::string, std::string> owner;
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    const FactorLevel& level = design.factors[f].levels[design.cells[cell][f]];
    for (const ConfigEdit& e : level.edits) {
      std::string key = e.file;
      for (const std::string& part : e.path) {
        key += "/" + part;
        const auto it = owner.find(key);
        if (it != owner.end() && it->second != design.factors[f].name)
          throw InputError(e.where + ": factors '" + it->second + "' and '" +
                           design.factors[f].name + "' both set " + key + " in " + cell_name(cell));
      }
      for (const auto& [k, name] : owner)
        if (k.rfind(key + "/", 0) == 0 && name != design.factors[f].name)
          throw InputError(e.where + ": factors '" + name + "' and '" + design.factors[f].name +
                           "' both set " + k + " in " + cell_name(cell));
      owner[key] = design.factors[f].name;
    }
    edits.insert(edits.end(), level.edits.begin(), level.edits.end());
  }
  apply_config_edits(files, edits);
  return files;
}

}  // namespace micro3d
