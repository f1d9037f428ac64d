#pragma once
// a headless OpenGL 3.3 core context on Mesa's surfaceless EGL platform
#include <EGL/egl.h>

namespace tcva::render {

class EglContext {
 public:
  // threads >= 0 sets llvmpipe's LP_NUM_THREADS unless the environment already does
  explicit EglContext(int threads);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  void make_current();

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace tcva::render
