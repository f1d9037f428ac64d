tcva_library(loop
  SOURCES src/worlds.cpp src/episode.cpp src/exploration.cpp src/collect.cpp src/drive.cpp src/inspect.cpp src/csv.cpp
  PUBLIC tcva_pipelines_config nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE spdlog::spdlog fmt::fmt)
target_include_directories(tcva_loop PUBLIC ${OpenCV_INCLUDE_DIRS})
