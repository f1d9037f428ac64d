tcva_library(run
  SOURCES src/commands.cpp src/run.cpp src/jobs.cpp src/run_drive.cpp
  PUBLIC tcva_loop tcva_report
  PRIVATE spdlog::spdlog fmt::fmt)
