# The simulated truth: what the robot explores and how it senses it.
hphs_object_library(hphs_truth
  world.cc
  physics.cc
  lidar.cc
  odometry.cc
  sensor_faults.cc
  ground_truth.cc
  generate.cc)
target_link_libraries(hphs_truth PUBLIC hphs_core PRIVATE box2d::box2d Eigen3::Eigen)
