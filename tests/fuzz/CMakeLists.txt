# libFuzzer targets for the inputs users hand tcva (cmake -DTCVA_FUZZ=ON with
# clang; the asan preset builds them with ASan + UBSan). Each is a CTest test
# (label `fuzz`) that fuzzes for TCVA_FUZZ_SECONDS from a starting corpus
# with its dictionary, both made by the fuzz_seeds test (make_seeds.sh, with
# the Release tcva of TCVA_SEED_TCVA) into build-asan/fuzz/start/, and from
# the regression inputs of tests/fuzz/regressions/<target>/; new inputs go to
# build-asan/fuzz/corpus/<target>/, crashes to build-asan/fuzz/artifacts/,
# the run's numbers to build-asan/fuzz/<target>.json (run_fuzzer.sh).
# The targets compile the few sources they test (the config loader and the
# CSV reader live in pipelines/, whose library links LibTorch) and link the
# torch-free libraries.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TCVA_FUZZ needs clang (Debian clang-14): cmake --preset asan")
endif()
set(TCVA_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz test runs")
set(fuzz_src ${CMAKE_SOURCE_DIR}/tests/fuzz)
set(TCVA_SEED_TCVA ${CMAKE_SOURCE_DIR}/build/tcva CACHE FILEPATH "the Release tcva that makes the fuzz seeds")
add_test(NAME fuzz_seeds COMMAND ${fuzz_src}/make_seeds.sh ${TCVA_SEED_TCVA} ${CMAKE_BINARY_DIR}/fuzz/start)
set_tests_properties(fuzz_seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

function(tcva_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_executable(fuzz_${name} ${fuzz_src}/${name}_fuzz.cpp ${ARG_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${ARG_INCLUDES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} yaml-cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${name}
    COMMAND ${fuzz_src}/run_fuzzer.sh ${name} $<TARGET_FILE:fuzz_${name}> ${TCVA_FUZZ_SECONDS} ${CMAKE_BINARY_DIR}/fuzz ${fuzz_src})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 900 FIXTURES_REQUIRED fuzz_seeds
                       ENVIRONMENT "TCVA_FUZZ_SEEDS=${CMAKE_BINARY_DIR}/fuzz/start/seeds;ASAN_OPTIONS=detect_leaks=1;LSAN_OPTIONS=suppressions=${fuzz_src}/lsan.supp:print_suppressions=0")
endfunction()

tcva_fuzzer(actions_csv
  SOURCES ${CMAKE_SOURCE_DIR}/pipelines/loop/src/csv.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/pipelines/loop/include ${CMAKE_SOURCE_DIR}/pipelines/config/include ${CMAKE_SOURCE_DIR}/tests/fuzz
  LIBS tcva_physics tcva_render tcva_dataset fmt::fmt)
tcva_fuzzer(config
  SOURCES ${CMAKE_SOURCE_DIR}/pipelines/config/src/config.cpp ${CMAKE_SOURCE_DIR}/plan/src/tuner.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/pipelines/config/include ${CMAKE_SOURCE_DIR}/plan/include ${CMAKE_SOURCE_DIR}/learn/include
  LIBS tcva_physics tcva_render tcva_dataset NLopt::nlopt_cxx fmt::fmt)
tcva_fuzzer(world_folder
  LIBS tcva_worldgen)
tcva_fuzzer(shard
  LIBS tcva_dataset)
tcva_fuzzer(checkpoint
  SOURCES ${CMAKE_SOURCE_DIR}/learn/src/checkpoint_files.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/learn/include ${CMAKE_SOURCE_DIR}/tests/fuzz
  LIBS tcva_dataset tcva_schema fmt::fmt)
