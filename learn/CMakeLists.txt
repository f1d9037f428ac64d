# learning: samples, models, losses (LibTorch, HDF5 through dataset/, Eigen; never Bullet or GL)
tcva_library(learn
  SOURCES src/samples.cpp src/attention.cpp src/model.cpp src/loss.cpp src/checkpoint.cpp src/inference.cpp src/trainer.cpp
  PUBLIC tcva_dataset tcva_schema tcva_worldgen ${TORCH_LIBRARIES}
  PRIVATE spdlog::spdlog fmt::fmt)
target_include_directories(tcva_learn PUBLIC ${TORCH_INCLUDE_DIRS})
# <torch/torch.h> costs ~20 s and 1.1 GB per file: compile it once
target_precompile_headers(tcva_learn PRIVATE <torch/torch.h>)
