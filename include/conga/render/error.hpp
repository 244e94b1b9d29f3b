#pragma once
/// \file
/// Exceptions thrown by conga::render. Bad arguments (sizes, cameras) throw std::invalid_argument;
/// failures of the platform (no GL context, a PNG that cannot be written) throw these.

#include <stdexcept>
#include <string>

namespace conga::render {

/// A rendering step failed at run time (GL error, shader compilation, PNG I/O).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// No OpenGL 3.3 core context could be created. The message lists every back-end that was tried
/// and why each one failed.
class ContextError : public RenderError {
 public:
  using RenderError::RenderError;
};

}  // namespace conga::render
