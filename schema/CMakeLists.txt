tcva_library(schema
  SOURCES src/yaml_archive.cpp src/yaml_include.cpp src/errors.cpp
  PUBLIC yaml-cpp tcva_base)
