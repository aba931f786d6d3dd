#include "app/cli_support.hpp"

#include <CLI/CLI.hpp>

namespace micro3d {

void add_config_dir_option(CLI::App& app, std::string& dir) {
  app.add_option("--config-dir", dir,
                 "Directory of world.yaml, units.yaml, scenarios.yaml and baseline.yaml "
                 "(default: $MICRO3D_CONFIG_DIR, else the source tree's configs/)");
}

}  // namespace micro3d
