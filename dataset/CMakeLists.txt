# the dataset format: HDF5 shards, manifest, validating reader (no Bullet, no GL)
find_package(OpenSSL REQUIRED)
tcva_library(dataset
  SOURCES src/shard_writer.cpp src/dataset.cpp
  PUBLIC nlohmann_json::nlohmann_json tcva_base
  PRIVATE ${HDF5_C_LIBRARIES} OpenSSL::Crypto)
target_include_directories(tcva_dataset PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
