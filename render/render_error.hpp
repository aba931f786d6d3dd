#pragma once
// Errors of micro3d-render. BadInput (exit 2): a missing or damaged replay, an
// unwritable output, an odd size, an unknown option value. RenderFailure
// (exit 1): the GL or codec library failed. what() is one line.
#include <stdexcept>

namespace micro3d::render {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RenderFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace micro3d::render
