#pragma once
// What every micro3d subcommand shares: exit codes and option helpers.
#include <string>

#include "base/atomic_file.hpp"

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace micro3d {

enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,        // the program itself failed (I/O error, internal error)
  kExitBadInput = 2,       // the user's input was wrong: options, files, values
  kExitInterrupted = 130,  // Ctrl-C: stopped at a consistent checkpoint
};

// A seed option's check: decimal digits that fit 64 bits; anything else is
// answered with the range in words, not a 300-digit floating-point bound.
CLI::Validator seed_validator();

// Adds --config-dir to `app`, storing into `dir`.
void add_config_dir_option(CLI::App& app, std::string& dir);

// require_writable_location, which the commands call before long work.

}  // namespace micro3d
