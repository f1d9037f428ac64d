cmake_minimum_required(VERSION 3.25)
project(tcva VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TCVA_BUILD_TESTS "build the GoogleTest suite" ON)
# sanitizers for the whole build, e.g. "address,undefined" (the asan preset of
# CMakePresets.json builds and runs the tests labelled `sanitize` with them)
set(TCVA_SANITIZE "" CACHE STRING "-fsanitize= list for every target (empty: none)")
if(TCVA_SANITIZE)
  add_compile_options(-fsanitize=${TCVA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TCVA_SANITIZE})
endif()
# libFuzzer targets (tests/fuzz/, clang only): everything compiled with its
# coverage instrumentation, the targets linked with -fsanitize=fuzzer
option(TCVA_FUZZ "build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(TCVA_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# the instruction set of the planner's LSTM kernel (learn/src/lstm_kernel.cpp);
# empty builds it for the compiler's default x86-64 (its cell loop measured
# 3.7x slower here)
set(TCVA_KERNEL_ARCH native CACHE STRING "-march= of the planner's LSTM kernel")

# every dependency comes from a Debian 12 package (scripts/setup.sh installs them)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# Bullet: module mode, its CONFIG files carry broken relative paths on Debian
find_package(Bullet REQUIRED MODULE)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
# learning and planning (linked by learn/ and the planner when they land;
# found here so that a broken setup fails at configure time)
find_package(Torch REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
# a plain find_package(NLopt) finds the C library; the C++ one lives in cmake/nlopt_cxx
find_package(NLopt CONFIG REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
# oneDNN (libdnnl-dev, the same 2.6 that LibTorch links) for the planner's
# products: its C API only, found directly since its CMake config insists on
# OpenCL, which the C API does not need
find_path(DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.h REQUIRED)
find_library(DNNL_LIBRARY NAMES dnnl REQUIRED)
add_library(tcva::dnnl INTERFACE IMPORTED)
target_include_directories(tcva::dnnl INTERFACE ${DNNL_INCLUDE_DIR})
target_link_libraries(tcva::dnnl INTERFACE ${DNNL_LIBRARY})
find_package(OpenMP REQUIRED COMPONENTS CXX)

# the git commit is recorded in run folders and dataset attributes
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE TCVA_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TCVA_GIT_COMMIT)
  set(TCVA_GIT_COMMIT unknown)
endif()

function(tcva_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(tcva_${name} STATIC ${ARG_SOURCES})
  target_include_directories(tcva_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(tcva_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(tcva_${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

add_subdirectory(base)
add_subdirectory(schema)
add_subdirectory(worldgen)
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(dataset)
add_subdirectory(learn)
add_subdirectory(plan)
add_subdirectory(pipelines)

# the README's link arrows, checked when configuring: what learn/ and plan/
# link, directly or through other targets, holds no Bullet, GL or OpenCV
function(tcva_link_closure item chain)
  string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
  if(item MATCHES "Bullet|OpenGL::|^GL$|^EGL$|libGL|libEGL|opencv")
    message(FATAL_ERROR "link check: ${chain} -> ${item}: learn and plan must not link Bullet, GL or OpenCV")
  endif()
  if(NOT TARGET "${item}" OR item IN_LIST TCVA_LINKS_SEEN)
    return()
  endif()
  set(TCVA_LINKS_SEEN ${TCVA_LINKS_SEEN} ${item} PARENT_SCOPE)
  get_target_property(type ${item} TYPE)
  set(deps "")
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(direct ${item} LINK_LIBRARIES)
    if(direct)
      list(APPEND deps ${direct})
    endif()
  endif()
  get_target_property(interface ${item} INTERFACE_LINK_LIBRARIES)
  if(interface)
    list(APPEND deps ${interface})
  endif()
  foreach(dep IN LISTS deps)
    tcva_link_closure("${dep}" "${chain} -> ${item}")
    set(TCVA_LINKS_SEEN ${TCVA_LINKS_SEEN} PARENT_SCOPE)
  endforeach()
endfunction()
foreach(target tcva_learn tcva_plan)
  set(TCVA_LINKS_SEEN "")
  tcva_link_closure(${target} "link")
endforeach()

if(TCVA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TCVA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
