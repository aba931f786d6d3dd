#include "app/record_command.hpp"

#include <CLI/CLI.hpp>

namespace micro3d {

void register_record_command(CLI::App& parent) {
  (void)parent;
}

}  // namespace micro3d
