# what every library needs and nothing heavy: files, Rng, the error base type,
# the stop request of Ctrl-C and SIGTERM
tcva_library(base SOURCES src/files.cpp src/interrupt.cpp)
