tcva_library(physics
  SOURCES src/drivetrain.cpp src/vehicle_sim.cpp
  PUBLIC tcva_worldgen Eigen3::Eigen
  PRIVATE ${BULLET_LIBRARIES})
# Bullet stays private: no public header includes it
target_include_directories(tcva_physics PRIVATE ${BULLET_INCLUDE_DIRS})
