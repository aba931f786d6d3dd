#pragma once
// Bad input from a user (a file, an option, a chromosome string). Programs
// print what() as one line and exit with code 2; it is never a crash.
#include <stdexcept>
#include <string>

namespace micro3d {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace micro3d
