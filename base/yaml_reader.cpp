#include "base/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "base/input_error.hpp"

namespace micro3d {

std::string place_of(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string where(const std::string& file, const YAML::Node& node) {
  return place_of(file, node) + ": ";
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node parse_yaml(const std::string& name, const std::string& text) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw InputError(name + ": file is empty");
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": YAML error: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  return parse_yaml(path, read_text_file(path));
}

MapReader::MapReader(std::string file, YAML::Node node, std::string path)
    : file_(std::move(file)), node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) fail_here("expected a mapping of keys to values");
  std::vector<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw InputError(where(file_, kv.first) + path_ + ": keys must be plain names");
    const std::string key = kv.first.Scalar();
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw InputError(where(file_, kv.first) + path_of(key) + ": duplicate key");
    seen.push_back(key);
  }
}

std::string MapReader::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  YAML::Node n = node_[key];
  throw InputError(where(file_, n.IsDefined() ? n : node_) + path_of(key) + ": " + message);
}

void MapReader::fail_here(const std::string& message) const {
  throw InputError(where(file_, node_) + (path_.empty() ? "document" : path_) + ": " + message);
}

bool MapReader::has(const std::string& key) const {
  return static_cast<bool>(node_[key]);
}

namespace {

// Levenshtein distance, for "did you mean" hints on misspelt keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

YAML::Node MapReader::node(const std::string& key) {
  YAML::Node n = node_[key];
  if (!n) {
    for (const auto& kv : node_) {
      const std::string present = kv.first.Scalar();
      if (edit_distance(present, key) <= 2)
        throw InputError(where(file_, kv.first) + path_of(present) +
                         ": unknown key (did you mean '" + key + "'?)");
    }
    fail_here("missing key '" + key + "'");
  }
  used_.push_back(key);
  return n;
}

double MapReader::number(const std::string& key, double lo, double hi) {
  YAML::Node n = node(key);
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(key, "expected a number");
  if (!std::isfinite(v)) fail(key, "must be finite");
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "must be in [" << lo << ", " << hi << "], got " << v;
    fail(key, msg.str());
  }
  return v;
}

int MapReader::integer(const std::string& key, int lo, int hi) {
  YAML::Node n = node(key);
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) fail(key, "expected an integer");
  if (v < lo || v > hi) {
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  }
  return static_cast<int>(v);
}

std::string MapReader::string(const std::string& key) {
  YAML::Node n = node(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices) {
  const std::string v = string(key);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "'" + v + "' is not one of: " + list);
}

Eigen::Vector3d MapReader::vector3(const std::string& key) {
  YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != 3) fail(key, "expected [x, y, z]");
  Eigen::Vector3d v;
  for (int a = 0; a < 3; ++a) {
    double x = 0;
    if (!n[a].IsScalar() || !YAML::convert<double>::decode(n[a], x) || !std::isfinite(x))
      fail(key, "expected [x, y, z] of finite numbers");
    v[a] = x;
  }
  return v;
}

MapReader MapReader::map(const std::string& key) {
  YAML::Node n = node(key);
  if (!n.IsMap()) fail(key, "expected a mapping of keys to values");
  return MapReader(file_, n, path_of(key));
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> k;
  for (const auto& kv : node_) k.push_back(kv.first.Scalar());
  return k;
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(used_.begin(), used_.end(), key) == used_.end())
      throw InputError(where(file_, kv.first) + path_of(key) + ": unknown key");
  }
}

}  // namespace micro3d
