include(GoogleTest)

# SANITIZE: the test runs under AddressSanitizer + UBSan (label `sanitize`,
# the asan preset); the others link LibTorch, whose uninstrumented allocator
# and OpenMP runtime are outside what the sanitizers can judge
function(tcva_test name)
  cmake_parse_arguments(ARG "SANITIZE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # one label a test (gtest_discover_tests passes a list on unquoted)
  set(label unit)
  if(ARG_SANITIZE)
    set(label sanitize)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${label})
endfunction()

tcva_test(base_tests SANITIZE
  SOURCES base/files_test.cpp base/error_test.cpp base/interrupt_test.cpp base/claim_test.cpp base/statistics_test.cpp base/json_integer_test.cpp
  LIBS tcva_base)

tcva_test(physics_tests SANITIZE
  SOURCES physics/drivetrain_test.cpp physics/vehicle_sim_test.cpp
  LIBS tcva_physics)

tcva_test(render_tests SANITIZE
  SOURCES render/renderer_test.cpp
  LIBS tcva_render)

tcva_test(schema_tests SANITIZE
  SOURCES schema/yaml_archive_test.cpp
  LIBS tcva_schema)

tcva_test(worldgen_tests SANITIZE
  SOURCES worldgen/generate_test.cpp worldgen/world_io_test.cpp
  LIBS tcva_worldgen ${OpenCV_LIBS})
target_include_directories(worldgen_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

tcva_test(pipelines_tests
  SOURCES pipelines/config_test.cpp pipelines/csv_test.cpp pipelines/episode_test.cpp pipelines/cli_test.cpp
          pipelines/collect_test.cpp pipelines/drive_test.cpp pipelines/plot_test.cpp pipelines/experiment_plan_test.cpp
  LIBS tcva_pipelines)
target_compile_definitions(pipelines_tests PRIVATE
  TCVA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TCVA_BINARY="$<TARGET_FILE:tcva>")
add_dependencies(pipelines_tests tcva)

# the README's main command, end to end, on the shipped quickstart config
add_test(NAME quickstart_run
  COMMAND ${CMAKE_COMMAND} -E env $<TARGET_FILE:tcva> run ${CMAKE_SOURCE_DIR}/configs/quickstart.yaml
          --runs ${CMAKE_BINARY_DIR}/test-runs --force)
set_tests_properties(quickstart_run PROPERTIES TIMEOUT 900 FIXTURES_SETUP quickstart)

# closed-loop driving and tuning on the quickstart's trained model
add_test(NAME quickstart_drive_and_tune
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/drive_tune_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs)
set_tests_properties(quickstart_drive_and_tune PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED quickstart)

# the run's report (table I, plots, overlays, HTML in Chromium) and a second run that skips every stage
add_test(NAME quickstart_report
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/run_report_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs)
set_tests_properties(quickstart_report PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED quickstart)

tcva_test(dataset_tests SANITIZE
  SOURCES dataset/dataset_test.cpp
  LIBS tcva_dataset ${HDF5_C_LIBRARIES})
target_include_directories(dataset_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

# the off-road experiment end to end at toy size: drive, tune, sweep, table II, fig. 6, maps
add_test(NAME offroad_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/offroad_run_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs)
set_tests_properties(offroad_run PROPERTIES TIMEOUT 1200)
# the short-section toy end to end at test size: the changed-step metric, the boundary-distance figure
add_test(NAME toy_short_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/toy_short_run_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs)
set_tests_properties(toy_short_run PROPERTIES TIMEOUT 900)
# docs/results/ stays within docs/results/budget.txt, and the check refuses what it should
add_test(NAME results_budget COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/results/budget_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(results_budget PROPERTIES TIMEOUT 60)
# no function over 120 lines, main over 80 (scripts/check_function_length.py)
add_test(NAME function_length COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_function_length.py)
set_tests_properties(function_length PROPERTIES TIMEOUT 60)
# bad input is a tcva::Error everywhere (base/error.h), never std::invalid_argument
add_test(NAME error_policy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/base/error_policy_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(error_policy PROPERTIES TIMEOUT 60)
# scripts/lean_results.py removes duplicate and thinned figures without leaving a broken link
add_test(NAME results_lean COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/results/lean_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(results_lean PROPERTIES TIMEOUT 60)
add_test(NAME icy_hill_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/icy_hill_run_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs)
set_tests_properties(icy_hill_run PROPERTIES TIMEOUT 1200)

# the run as independent jobs: the list, claims racing, a killed job taken over, blocks of a drive
add_test(NAME run_jobs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipelines/jobs_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs/jobs)
set_tests_properties(run_jobs PROPERTIES TIMEOUT 1200)

# the same run submitted to a real single-node Slurm (scripts/slurm_submit.sh), compared with a serial run
add_test(NAME slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs/slurm)
set_tests_properties(slurm PROPERTIES TIMEOUT 1200 LABELS cluster SKIP_RETURN_CODE 77)

# python/tcva_dataset.py: the same samples, first window and split as tcva train (Debian's /usr/bin/python3)
add_executable(window_dump python/window_dump.cpp)
target_link_libraries(window_dump PRIVATE tcva_learn)
add_test(NAME python_loader
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/python_loader_test.sh $<TARGET_FILE:tcva> $<TARGET_FILE:window_dump> ${CMAKE_SOURCE_DIR})
set_tests_properties(python_loader PROPERTIES TIMEOUT 300)

add_test(NAME dataset_opens_in_h5py
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dataset/h5py_test.sh $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR})

tcva_test(learn_tests
  SOURCES learn/attention_test.cpp learn/model_test.cpp learn/samples_test.cpp learn/inference_test.cpp learn/lstm_kernel_test.cpp learn/lstm_sequence_test.cpp learn/adam_step_test.cpp learn/terrain_change_test.cpp learn/event_metrics_test.cpp learn/lock_benefit_test.cpp support/malloc_tuning.cpp
  LIBS tcva_learn tcva_render)
target_precompile_headers(learn_tests PRIVATE <torch/torch.h>)

tcva_test(learn_train_tests
  SOURCES learn/train_test.cpp support/malloc_tuning.cpp
  LIBS tcva_learn tcva_pipelines)
target_compile_definitions(learn_train_tests PRIVATE TCVA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TCVA_BINARY="$<TARGET_FILE:tcva>")
add_dependencies(learn_train_tests tcva)
target_precompile_headers(learn_train_tests REUSE_FROM learn_tests)

tcva_test(plan_tests
  SOURCES plan/cem_test.cpp plan/planner_test.cpp plan/tuner_test.cpp support/malloc_tuning.cpp
  LIBS tcva_plan)
target_precompile_headers(plan_tests REUSE_FROM learn_tests)

# the fault-injection suite: signals, kills and a full disk (an LD_PRELOAD shim)
# at fixed and seeded random moments of run, collect and train, each resumed
# and compared with an uninterrupted run (results.json -> scripts/reliability_table.py)
add_library(tcva_fail_writes MODULE faults/fail_writes.c)
target_link_libraries(tcva_fail_writes PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(tcva_fail_writes PROPERTIES PREFIX "")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME faults
  COMMAND ${CMAKE_COMMAND} -E env TCVA_FAIL_WRITES_SO=$<TARGET_FILE:tcva_fail_writes>
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/faults/fault_suite.py $<TARGET_FILE:tcva> ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/test-runs/faults --random 1 --seed 1)
set_tests_properties(faults PROPERTIES LABELS faults TIMEOUT 1500)
add_dependencies(pipelines_tests tcva_fail_writes)
