#include "loaders/config_files.hpp"

#include <cstdint>
#include <filesystem>

#include "base/atomic_file.hpp"
#include "base/digest.hpp"
#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFolders[] = {"experiments", "controllers"};

}  // namespace

ConfigFiles read_config_files(const std::string& dir) {
  ConfigFiles files;
  if (!fs::is_directory(dir)) throw InputError(dir + ": no such configuration directory");
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file())
      files[e.path().filename().string()] = read_text_file(e.path().string());
  }
  for (const char* folder : kFolders) {
    const fs::path sub = fs::path(dir) / folder;
    if (!fs::is_directory(sub)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(sub)) {
      if (e.is_regular_file())
        files[std::string(folder) + "/" + e.path().filename().string()] =
            read_text_file(e.path().string());
    }
  }
  return files;
}

void write_config_files(const std::string& dir, const ConfigFiles& files) {
  for (const auto& [name, text] : files) {
    const fs::path p = fs::path(dir) / name;
    fs::create_directories(p.parent_path());
    write_file_atomically(p.string(), text);
  }
}

std::string config_digest(const std::string& text) {
  return "fnv1a64:" + digest_hex(fnv1a64(text));
}

std::string first_difference(const ConfigFiles& a, const ConfigFiles& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() || j != b.end()) {
    if (j == b.end() || (i != a.end() && i->first < j->first)) return i->first;
    if (i == a.end() || j->first < i->first) return j->first;
    if (i->second != j->second) return i->first;
    ++i, ++j;
  }
  return "";
}

}  // namespace micro3d
