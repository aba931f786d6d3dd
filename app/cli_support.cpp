#include "app/cli_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "base/input_error.hpp"

namespace micro3d {

void add_config_dir_option(CLI::App& app, std::string& dir) {
  app.add_option("--config-dir", dir,
                 "Directory of world.yaml, units.yaml, scenarios.yaml and baseline.yaml "
                 "(default: $MICRO3D_CONFIG_DIR, else the source tree's configs/)");
}

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) {
        const bool digits =
            !text.empty() && text.size() <= 20 &&
            std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
        // 20 digits may still overflow: compare with 2^64 - 1 as text.
        const std::string max = "18446744073709551615";
        if (digits && (text.size() < max.size() || text <= max)) return std::string();
        return "'" + text + "': a seed is a whole number from 0 to " + max;
      },
      "SEED", "seed");
}

}  // namespace micro3d
