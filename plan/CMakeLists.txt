# planning: CEM, reward terms and the model-predictive planner (LibTorch through learn/)
tcva_library(plan
  SOURCES src/cem.cpp src/rewards.cpp src/event_model.cpp src/planner.cpp src/bench_plan.cpp src/tuner.cpp
  PUBLIC tcva_learn tcva_base tcva_schema nlohmann_json::nlohmann_json
  PRIVATE NLopt::nlopt_cxx spdlog::spdlog fmt::fmt)
# the same flags as learn/: reuse its precompiled <torch/torch.h>
target_precompile_headers(tcva_plan REUSE_FROM tcva_learn)
# CEM and the tuner never touch LibTorch
set_source_files_properties(src/cem.cpp src/tuner.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
