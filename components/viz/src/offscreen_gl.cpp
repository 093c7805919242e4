#include "footfall/viz/offscreen_gl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <fmt/format.h>

namespace footfall::viz {
namespace {

[[noreturn]] void Fail(const char* step) {
  throw OffscreenGlUnavailable(fmt::format("no offscreen OpenGL: {} failed (EGL error 0x{:04x}); Debian needs libegl1, "
                                           "libegl-mesa0 and libgl1-mesa-dri",
                                           step, static_cast<unsigned>(eglGetError())));
}

}  // namespace

OffscreenGl::OffscreenGl() {
  // The surfaceless platform needs no X server, no Wayland and no /dev/dri device.
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) Fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) Fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) Fail("eglInitialize");
  display_ = display;
  const EGLint config_attributes[] = {EGL_RED_SIZE,     8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                      EGL_DEPTH_SIZE,   24, EGL_STENCIL_SIZE, 8,
                                      EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      // The default asks for window surfaces, which the surfaceless
                                      // platform has none of; its configs are pbuffer ones.
                                      EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &configs) || configs < 1) {
    eglTerminate(display);
    Fail("eglChooseConfig (RGBA8, depth 24, stencil 8, desktop OpenGL)");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    Fail("eglBindAPI(EGL_OPENGL_API)");
  }
  // No version asked for: the driver's highest compatibility-profile context.
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    Fail("eglCreateContext");
  }
  context_ = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    Fail("eglMakeCurrent (surfaceless)");
  }
  // Through EGL, so this library links no GL library of its own (as MuJoCo does).
  using GetString = const GLubyte* (*)(GLenum);
  const auto get_string = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
  const auto text = [get_string](GLenum what) {
    const auto* s = get_string ? reinterpret_cast<const char*>(get_string(what)) : nullptr;
    return std::string(s ? s : "?");
  };
  description_ = fmt::format("{}, OpenGL {} ({})", text(GL_VENDOR), text(GL_VERSION), text(GL_RENDERER));
}

OffscreenGl::~OffscreenGl() {
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  eglTerminate(display);
}

}  // namespace footfall::viz
