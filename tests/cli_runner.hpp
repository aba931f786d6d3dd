#pragma once
// Runs the micro3d binary as a user would and checks the house rules for bad
// input: one line on stderr, exit code 2, nothing on stdout.
#include <string>

namespace micro3d::test {

struct CommandResult {
  int code = -1;
  std::string out, err;
};

CommandResult run(const std::string& args);  // the micro3d binary
CommandResult run_program(const std::string& binary, const std::string& args);
// micro3d ARGS, sent SIGINT (a terminal's Ctrl-C) once `ready` exists, or
// after 30 s: a signal before the program's handler is installed would kill
// it with the same status 130 and no message. `ready` is a path without
// spaces or quotes.
CommandResult run_interrupted(const std::string& args, const std::string& ready);
int lines(const std::string& s);
void expect_bad_input(const std::string& args, const std::string& part);
// A fresh path in the temporary directory (removed if it existed).
std::string temp_path(const std::string& name);

}  // namespace micro3d::test
