#include "app/cli_support.hpp"

#include <unistd.h>

#include <filesystem>

#include <CLI/CLI.hpp>

#include "base/input_error.hpp"

namespace micro3d {

void add_config_dir_option(CLI::App& app, std::string& dir) {
  app.add_option("--config-dir", dir,
                 "Directory of world.yaml, units.yaml, scenarios.yaml and baseline.yaml "
                 "(default: $MICRO3D_CONFIG_DIR, else the source tree's configs/)");
}

void require_writable_location(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(path + ": the directory " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(path + ": the directory " + dir.string() + " is not writable");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not a file");
}

}  // namespace micro3d
