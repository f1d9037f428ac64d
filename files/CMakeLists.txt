tcva_library(files SOURCES src/files.cpp)
