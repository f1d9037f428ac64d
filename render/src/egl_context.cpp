#include "egl_context.h"

#include <EGL/eglext.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tcva::render {

namespace {
std::string egl_error() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", eglGetError());
  return buf;
}
}  // namespace

EglContext::EglContext(int threads) {
  if (threads >= 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), /*overwrite=*/0);
  display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY)
    throw std::runtime_error("EGL: no surfaceless Mesa display (is libegl-mesa0 installed?), error " + egl_error());
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) throw std::runtime_error("EGL: eglInitialize failed, error " + egl_error());
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: OpenGL API unavailable, error " + egl_error());
  // a pbuffer-capable config: without EGL_PBUFFER_BIT Mesa offers none here
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1)
    throw std::runtime_error("EGL: no suitable config, error " + egl_error());
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
  if (context_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL: cannot create an OpenGL 3.3 core context, error " + egl_error());
  make_current();
}

EglContext::~EglContext() {
  if (display_ != EGL_NO_DISPLAY) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // the display is shared process-wide by Mesa; terminating it would break other renderers
  }
}

void EglContext::make_current() {
  if (eglGetCurrentContext() == context_) return;
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw std::runtime_error("EGL: eglMakeCurrent failed, error " + egl_error());
}

}  // namespace tcva::render
