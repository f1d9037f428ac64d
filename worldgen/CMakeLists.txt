tcva_library(worldgen
  SOURCES src/noise.cpp src/world.cpp src/generate.cpp src/transforms.cpp src/world_io.cpp
  PUBLIC tcva_base tcva_schema ${OpenCV_LIBS})
# public: world_io.h hands out the preview as a cv::Mat
target_include_directories(tcva_worldgen PUBLIC ${OpenCV_INCLUDE_DIRS})
