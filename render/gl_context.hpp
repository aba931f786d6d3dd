#pragma once
// An off-screen OpenGL 3.3 core context with no display: OSMesa (the default)
// or EGL on Mesa's surfaceless platform (OSMesa is gone from Mesa 25.1 on; the
// EGL path keeps the renderer working there). Rendering goes to framebuffer
// objects, so neither needs a window or a real default framebuffer.
#include <memory>
#include <string>

#include "render/gl_api.hpp"

namespace micro3d::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  const GlApi& gl() const { return gl_; }
  std::string renderer() const;  // GL_RENDERER, GL_VERSION
  virtual const char* backend() const = 0;

 protected:
  void load(void* (*lookup)(const char*));
  GlApi gl_;
};

// `backend`: "osmesa", "egl", or "auto" (OSMesa when its library loads and
// makes a context, else EGL). Throws RenderFailure naming what failed.
std::unique_ptr<GlContext> create_gl_context(const std::string& backend);

}  // namespace micro3d::render
