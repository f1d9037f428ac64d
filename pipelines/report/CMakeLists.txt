tcva_library(report
  SOURCES src/document.cpp src/plot.cpp src/overlays.cpp src/experiment_report.cpp src/drive_report.cpp src/hill_report.cpp
  PUBLIC tcva_loop
  PRIVATE spdlog::spdlog fmt::fmt OpenSSL::Crypto)
