# learning: samples, models, losses (LibTorch, HDF5 through dataset/, Eigen; never Bullet or GL)
tcva_library(learn
  SOURCES src/samples.cpp src/attention.cpp src/model.cpp src/loss.cpp src/checkpoint.cpp src/checkpoint_files.cpp src/inference.cpp src/lstm_kernel.cpp
          src/lstm_sequence.cpp src/adam_step.cpp src/trainer.cpp src/terrain_change.cpp src/event_metrics.cpp src/lock_benefit.cpp
  PUBLIC tcva_dataset tcva_schema tcva_base ${TORCH_LIBRARIES}
  PRIVATE spdlog::spdlog fmt::fmt tcva::dnnl ${OpenMP_CXX_LIBRARIES})
target_include_directories(tcva_learn PUBLIC ${TORCH_INCLUDE_DIRS})
# <torch/torch.h> costs ~20 s and 1.1 GB per file: compile it once
target_precompile_headers(tcva_learn PRIVATE <torch/torch.h>)
# the planner's LSTM kernel (torch-free): the pool's erf vectorises through
# libmvec, and the cell's inlined exp at all, only under -ffast-math, which stays a compile option of this one
# file (never a link option, so no flush-to-zero elsewhere); so does
# -fopenmp, which would otherwise change the flags of the shared PCH
set(kernel_options -O3 -ffast-math ${OpenMP_CXX_FLAGS})
if(TCVA_KERNEL_ARCH)
  list(APPEND kernel_options -march=${TCVA_KERNEL_ARCH})
endif()
set_source_files_properties(src/lstm_kernel.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS "${kernel_options}")
