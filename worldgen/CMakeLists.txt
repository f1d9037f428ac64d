tcva_library(worldgen
  SOURCES src/noise.cpp src/world.cpp src/generate.cpp src/transforms.cpp src/world_io.cpp
  PUBLIC tcva_schema
  PRIVATE ${OpenCV_LIBS})
target_include_directories(tcva_worldgen PRIVATE ${OpenCV_INCLUDE_DIRS})
