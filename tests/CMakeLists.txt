include(GoogleTest)

function(tcva_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

tcva_test(physics_tests
  SOURCES physics/drivetrain_test.cpp physics/vehicle_sim_test.cpp
  LIBS tcva_physics)

tcva_test(render_tests
  SOURCES render/renderer_test.cpp
  LIBS tcva_render)

tcva_test(schema_tests
  SOURCES schema/yaml_archive_test.cpp
  LIBS tcva_schema)

tcva_test(worldgen_tests
  SOURCES worldgen/generate_test.cpp worldgen/world_io_test.cpp
  LIBS tcva_worldgen ${OpenCV_LIBS})
target_include_directories(worldgen_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
