#pragma once
// Errors of micro3d-render. BadInput (exit 2) is base's InputError, the one
// type for bad input: a missing or damaged replay, an unwritable output, an
// odd size, an unknown option value, a malformed style file. RenderFailure
// (exit 1): the GL or codec library failed. what() is one line.
#include <stdexcept>

#include "base/input_error.hpp"

namespace micro3d::render {

using BadInput = micro3d::InputError;

class RenderFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace micro3d::render
