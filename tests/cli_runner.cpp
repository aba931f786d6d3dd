#include "tests/cli_runner.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace micro3d::test {

CommandResult run(const std::string& args) {
  return run_program(MICRO3D_BINARY, args);
}

CommandResult run_program(const std::string& binary, const std::string& args) {
  const std::string err_path =
      (std::filesystem::temp_directory_path() / ("micro3d_cli_test_" + std::to_string(::getpid())))
          .string();
  const std::string command = binary + " " + args + " 2>" + err_path;
  CommandResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  std::filesystem::remove(err_path);
  return r;
}

CommandResult run_interrupted(const std::string& args, const std::string& ready) {
  const std::string script = std::string(MICRO3D_BINARY) + " " + args +
                             " & p=$!; n=0; while [ ! -e " + ready +
                             " ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; "
                             "kill -INT $p; wait $p";
  return run_program("sh", "-c '" + script + "'");
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

void expect_bad_input(const std::string& args, const std::string& part) {
  const CommandResult r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << args;
}

std::string temp_path(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("micro3d_cli_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

}  // namespace micro3d::test
