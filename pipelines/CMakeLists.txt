find_package(OpenSSL REQUIRED)
# the git commit recorded in run folders and dataset attributes, refreshed at
# every build (a commit without a re-configure still names itself)
set(TCVA_GIT_COMMIT_CPP ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(tcva_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${TCVA_GIT_COMMIT_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${TCVA_GIT_COMMIT_CPP}
  COMMENT "recording the git commit built")
tcva_library(pipelines
  SOURCES src/config.cpp src/worlds.cpp src/episode.cpp src/csv.cpp src/exploration.cpp src/collect.cpp src/inspect.cpp src/overlays.cpp
          src/stages.cpp src/drive.cpp
          src/run.cpp src/run_jobs.cpp src/run_drive.cpp src/experiment_report.cpp src/drive_report.cpp src/hill_report.cpp src/report.cpp
          ${TCVA_GIT_COMMIT_CPP}
  PUBLIC tcva_worldgen tcva_physics tcva_render tcva_dataset tcva_learn tcva_plan nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE ${OpenCV_LIBS} spdlog::spdlog fmt::fmt OpenSSL::Crypto)
target_include_directories(tcva_pipelines PRIVATE ${OpenCV_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/src)
add_dependencies(tcva_pipelines tcva_git_commit)
target_compile_definitions(tcva_pipelines PRIVATE
  TCVA_VERSION="${PROJECT_VERSION}" TCVA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(tcva app/main.cpp)
target_link_libraries(tcva PRIVATE tcva_pipelines CLI11::CLI11 spdlog::spdlog fmt::fmt)
# the command sits at build/tcva
set_target_properties(tcva PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
