tcva_library(schema
  SOURCES src/yaml_archive.cpp src/errors.cpp
  PUBLIC yaml-cpp)
