# what every library needs and nothing heavy: files, Rng, the error base type,
# the stop request of Ctrl-C and SIGTERM, claims on shared work, the statistics
# of every table (mean ± sd, the paired bootstrap), integers read from JSON
# files without a cast (json_integer.h)
find_package(Threads REQUIRED)
tcva_library(base SOURCES src/files.cpp src/interrupt.cpp src/claim.cpp src/statistics.cpp PRIVATE fmt::fmt PUBLIC Threads::Threads nlohmann_json::nlohmann_json)
