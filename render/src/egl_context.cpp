#include "egl_context.h"

#include <EGL/eglext.h>

#include <cstdlib>
#include <string>

#include "tcva/base/error.h"

namespace tcva::render {

namespace {
std::string egl_error() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", eglGetError());
  return buf;
}

// a machine that cannot render: what failed, the EGL error, and what to install
// (exit 2: fixed by setting the machine up, not by changing tcva)
[[noreturn]] void fail(const std::string& what) {
  throw Error("EGL: " + what + " (EGL error " + egl_error() +
              "). tcva renders headless through Mesa's surfaceless EGL: install libegl-mesa0 and libgl1-mesa-dri "
              "(scripts/setup.sh does), and check that __EGL_VENDOR_LIBRARY_FILENAMES, if set, names Mesa's "
              "/usr/share/glvnd/egl_vendor.d/50_mesa.json");
}
}  // namespace

EglContext::EglContext(int threads) {
  if (threads >= 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), /*overwrite=*/0);
  display_ = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY)
    fail("no surfaceless Mesa display (no EGL vendor library was found)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize failed on the surfaceless display (no GL driver)");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("the OpenGL API is unavailable");
  // a pbuffer-capable config: without EGL_PBUFFER_BIT Mesa offers none here
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1)
    fail("no RGB8 + depth-24 pbuffer config");
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
  if (context_ == EGL_NO_CONTEXT) fail("cannot create an OpenGL 3.3 core context (the driver is older or not Mesa's)");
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
    fail("eglMakeCurrent failed");
}

}  // namespace tcva::render
