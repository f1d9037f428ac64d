# what the build is (version, git commit, source tree), recorded in run folders
# and dataset attributes; written at every build, so that a commit without a
# re-configure still names itself (only build_info.cpp recompiles when it changes)
set(TCVA_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(tcva_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DTCVA_VERSION=${PROJECT_VERSION} -DOUTPUT=${TCVA_BUILD_INFO_CPP}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/src/build_info.cpp.in -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${TCVA_BUILD_INFO_CPP}
  COMMENT "recording the git commit built")
tcva_library(pipelines_config
  SOURCES src/config.cpp src/experiment_plan.cpp ${TCVA_BUILD_INFO_CPP}
  PUBLIC tcva_worldgen tcva_physics tcva_render tcva_dataset tcva_learn tcva_plan yaml-cpp
  PRIVATE fmt::fmt)
add_dependencies(tcva_pipelines_config tcva_build_info)
