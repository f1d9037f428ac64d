# what every library needs and nothing heavy: files, Rng, the error base type
tcva_library(base SOURCES src/files.cpp)
