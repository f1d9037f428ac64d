tcva_library(render
  SOURCES src/camera.cpp src/egl_context.cpp src/ground_texture.cpp src/renderer.cpp
  PUBLIC tcva_worldgen Eigen3::Eigen
  PRIVATE OpenGL::EGL OpenGL::OpenGL)
