#pragma once
// Strict reading of YAML configuration: every error names the file, line,
// column and key path, and keys nobody asked for are errors (a typo must not
// be silently ignored).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "base/enum_names.hpp"

namespace micro3d {

// A whole file as text; throws InputError "FILE: cannot open file".
std::string read_text_file(const std::string& path);
// Parses YAML text called `name` in messages; throws InputError "NAME: ..."
// or "NAME:LINE:COL: ...".
YAML::Node parse_yaml(const std::string& name, const std::string& text);
YAML::Node load_yaml_file(const std::string& path);  // parse_yaml(path, read_text_file(path))

// A YAML mapping whose keys are read one by one and then checked with finish().
class MapReader {
 public:
  // Throws unless `node` is a mapping (without duplicate keys).
  MapReader(std::string file, YAML::Node node, std::string path);

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key);  // required
  double number(const std::string& key, double lo, double hi);
  int integer(const std::string& key, int lo, int hi);
  std::string string(const std::string& key);
  // One of `choices`; the error lists them.
  std::string choice(const std::string& key, const std::vector<std::string>& choices);
  // The enum value named by `key`, one of `table`'s names; the error lists them.
  template <typename E, std::size_t N>
  E choice(const std::string& key, const EnumNames<E, N>& table) {
    return *value_named(table, choice(key, names_of(table)));
  }
  Eigen::Vector3d vector3(const std::string& key);
  MapReader map(const std::string& key);
  // The keys of this mapping, in file order.
  std::vector<std::string> keys() const;

  // Throws for the first key never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;
  const std::string& file() const { return file_; }
  std::string path_of(const std::string& key) const;

 private:
  std::string file_;
  YAML::Node node_;
  std::string path_;
  mutable std::vector<std::string> used_;
};

// "FILE:LINE:COL" of a node (line and column 1-based), or "FILE" when the
// node has no mark.
std::string place_of(const std::string& file, const YAML::Node& node);

// place_of(...) + ": ", the start of a message about the node.
std::string where(const std::string& file, const YAML::Node& node);

}  // namespace micro3d
