#include "render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

// OSMesa is opened at run time, not linked: Mesa 25.1 and later ship no
// libOSMesa, and the program must still start there and fall back to EGL.
struct OsmesaLibrary {
  void* handle = nullptr;
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
};

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary lib = [] {
    OsmesaLibrary l;
    // MICRO3D_OSMESA_LIBRARY names another library file (an OSMesa built
    // elsewhere; the tests point it at nothing to exercise the fallback).
    if (const char* path = std::getenv("MICRO3D_OSMESA_LIBRARY"); path && *path) {
      l.handle = ::dlopen(path, RTLD_NOW | RTLD_LOCAL);
    } else {
      for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
        l.handle = ::dlopen(name, RTLD_NOW | RTLD_LOCAL);
        if (l.handle) break;
      }
    }
    if (!l.handle) return l;
    l.create =
        reinterpret_cast<decltype(l.create)>(::dlsym(l.handle, "OSMesaCreateContextAttribs"));
    l.make_current =
        reinterpret_cast<decltype(l.make_current)>(::dlsym(l.handle, "OSMesaMakeCurrent"));
    l.destroy = reinterpret_cast<decltype(l.destroy)>(::dlsym(l.handle, "OSMesaDestroyContext"));
    l.get_proc = reinterpret_cast<decltype(l.get_proc)>(::dlsym(l.handle, "OSMesaGetProcAddress"));
    return l;
  }();
  return lib;
}

void* osmesa_lookup(const char* name) {
  return reinterpret_cast<void*>(osmesa().get_proc(name));
}

void* egl_lookup(const char* name) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

class OsmesaContext : public GlContext {
 public:
  OsmesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    const OsmesaLibrary& lib = osmesa();
    if (!lib.create || !lib.make_current || !lib.destroy || !lib.get_proc)
      throw RenderFailure("OSMesa: libOSMesa is not installed (try --gl egl)");
    context_ = lib.create(attributes, nullptr);
    if (!context_) throw RenderFailure("OSMesa: cannot create an OpenGL 3.3 core context");
    try {
      // The default framebuffer is never drawn to (framebuffer objects are),
      // but OSMesa needs one to make the context current.
      if (!lib.make_current(context_, dummy_, GL_UNSIGNED_BYTE, 1, 1))
        throw RenderFailure("OSMesa: cannot make the context current");
      load(osmesa_lookup);
    } catch (...) {
      lib.destroy(context_);  // no destructor runs for a constructor that throws
      throw;
    }
  }
  ~OsmesaContext() override { osmesa().destroy(context_); }
  const char* backend() const override { return "osmesa"; }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char dummy_[4] = {};
};

class EglContext : public GlContext {
 public:
  EglContext() {
    // Mesa's surfaceless platform needs no display server; without a GPU it
    // falls back to its software rasteriser.
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw RenderFailure("EGL: no eglGetPlatformDisplayEXT");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
      throw RenderFailure("EGL: cannot initialise the surfaceless platform");
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderFailure("EGL: no desktop OpenGL");
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                        EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    eglChooseConfig(display_, config_attributes, &config, 1, &configs);
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         3,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    context_ = eglCreateContext(display_, configs > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                                context_attributes);
    if (context_ == EGL_NO_CONTEXT)
      throw RenderFailure("EGL: cannot create an OpenGL 3.3 core context");
    try {
      if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        throw RenderFailure("EGL: cannot make the context current without a surface");
      load(egl_lookup);
    } catch (...) {
      release();  // no destructor runs for a constructor that throws
      throw;
    }
  }
  ~EglContext() override { release(); }
  const char* backend() const override { return "egl"; }

 private:
  // The display is not terminated: Mesa's eglTerminate unloads its driver
  // and loses track of two small objects it still holds, which
  // LeakSanitizer then reports against an unknown module. A display left
  // initialised until the process exits costs nothing.
  void release() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

void GlContext::load(void* (*lookup)(const char*)) {
  std::vector<std::string> missing;
#define MICRO3D_GL_LOAD(type, name)                      \
  gl_.name = reinterpret_cast<type>(lookup("gl" #name)); \
  if (!gl_.name) missing.push_back("gl" #name);
  MICRO3D_GL_FUNCTIONS(MICRO3D_GL_LOAD)
#undef MICRO3D_GL_LOAD
  if (!missing.empty())
    throw RenderFailure(std::string(backend()) + ": the OpenGL driver lacks " + missing.front());
}

std::string GlContext::renderer() const {
  auto text = [&](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(e));
    return std::string(s ? s : "?");
  };
  return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

std::unique_ptr<GlContext> create_gl_context(const std::string& backend) {
  if (backend == "osmesa") return std::make_unique<OsmesaContext>();
  if (backend == "egl") return std::make_unique<EglContext>();
  if (backend == "auto") {
    try {
      return std::make_unique<OsmesaContext>();
    } catch (const RenderFailure&) {
      return std::make_unique<EglContext>();
    }
  }
  throw BadInput("--gl: unknown back-end '" + backend + "' (auto, osmesa or egl)");
}

}  // namespace micro3d::render
