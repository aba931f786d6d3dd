#pragma once
// Owning handles for OpenGL objects (buffers, vertex arrays, framebuffers,
// renderbuffers, shaders, programs): each deletes its object through the
// context's own functions when it goes, so a constructor that throws half
// way leaves nothing behind. The context must outlive its handles.
#include <utility>

#include "render/gl_api.hpp"

namespace micro3d::render {

class GlObject {
 public:
  using Delete = void (*)(const GlApi&, unsigned);

  GlObject() = default;
  GlObject(const GlApi& gl, unsigned name, Delete del) : gl_(&gl), name_(name), delete_(del) {}
  ~GlObject() { reset(); }
  GlObject(GlObject&& o) noexcept
      : gl_(o.gl_), name_(std::exchange(o.name_, 0)), delete_(o.delete_) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = o.gl_;
      name_ = std::exchange(o.name_, 0);
      delete_ = o.delete_;
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  unsigned get() const { return name_; }

 private:
  void reset() {
    if (name_ != 0) delete_(*gl_, name_);
    name_ = 0;
  }

  const GlApi* gl_ = nullptr;
  unsigned name_ = 0;  // 0: none (GL never names an object 0)
  Delete delete_ = nullptr;
};

inline GlObject gen_buffer(const GlApi& gl) {
  unsigned name = 0;
  gl.GenBuffers(1, &name);
  return {gl, name, [](const GlApi& g, unsigned n) { g.DeleteBuffers(1, &n); }};
}

inline GlObject gen_vertex_array(const GlApi& gl) {
  unsigned name = 0;
  gl.GenVertexArrays(1, &name);
  return {gl, name, [](const GlApi& g, unsigned n) { g.DeleteVertexArrays(1, &n); }};
}

inline GlObject gen_framebuffer(const GlApi& gl) {
  unsigned name = 0;
  gl.GenFramebuffers(1, &name);
  return {gl, name, [](const GlApi& g, unsigned n) { g.DeleteFramebuffers(1, &n); }};
}

inline GlObject gen_renderbuffer(const GlApi& gl) {
  unsigned name = 0;
  gl.GenRenderbuffers(1, &name);
  return {gl, name, [](const GlApi& g, unsigned n) { g.DeleteRenderbuffers(1, &n); }};
}

inline GlObject create_shader(const GlApi& gl, GLenum kind) {
  return {gl, gl.CreateShader(kind), [](const GlApi& g, unsigned n) { g.DeleteShader(n); }};
}

inline GlObject create_program(const GlApi& gl) {
  return {gl, gl.CreateProgram(), [](const GlApi& g, unsigned n) { g.DeleteProgram(n); }};
}

}  // namespace micro3d::render
