# the pipelines in rooms, each a library that links only the rooms below it:
#   config/  the YAML config, the run-folder layout and the build's identity
#   loop/    the closed loop: worlds, episodes, exploration, collection, drives, inspection
#   report/  the report document, figures, overlays and every table of a run's report
#   run/     the job graph of `tcva run`, its drive and tune jobs, and the commands behind `tcva`
#   app/     the `tcva` command line: main.cpp parses, <name>_command.cpp does each subcommand
# (a CMake check below keeps loop free of report and run, and report free of run)
find_package(OpenSSL REQUIRED)
add_subdirectory(config)
add_subdirectory(loop)
add_subdirectory(report)
add_subdirectory(run)

# every room, for the tests and benchmarks that drive the pipelines
add_library(tcva_pipelines INTERFACE)
target_link_libraries(tcva_pipelines INTERFACE tcva_pipelines_config tcva_loop tcva_report tcva_run)

add_executable(tcva app/main.cpp app/config_command.cpp app/worldgen_command.cpp app/collect_command.cpp
  app/train_command.cpp app/drive_command.cpp app/run_command.cpp app/bench_command.cpp app/summary_tables.cpp)
target_link_libraries(tcva PRIVATE tcva_run CLI11::CLI11 spdlog::spdlog fmt::fmt)
# the command sits at build/tcva
set_target_properties(tcva PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# the rooms' layering: a room links no room above it
function(tcva_room_check target)
  get_target_property(deps ${target} LINK_LIBRARIES)
  foreach(d ${deps})
    foreach(above ${ARGN})
      if(d STREQUAL above)
        message(FATAL_ERROR "room check: ${target} links ${above}, a room above it")
      endif()
    endforeach()
  endforeach()
endfunction()
tcva_room_check(tcva_pipelines_config tcva_loop tcva_report tcva_run)
tcva_room_check(tcva_loop tcva_report tcva_run)
tcva_room_check(tcva_report tcva_run)
