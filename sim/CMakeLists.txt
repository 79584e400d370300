# sim/core: geometry, occupancy grid, scan, noise, errors, strict YAML, file
# writing. sim/truth: the simulated world (world, physics, LiDAR, ground
# truth, generated worlds, odometry drift, sensor faults), Box2D inside.
# sim/mapping: the robot's own estimate (mapper, scan matching).
add_subdirectory(core)
add_subdirectory(truth)
add_subdirectory(mapping)

add_library(hphs_sim SHARED)
hphs_shared_library(hphs_sim sim)
target_link_libraries(hphs_sim PUBLIC yaml-cpp PRIVATE hphs_core hphs_truth hphs_mapping box2d::box2d)

# sim/truth/import: other scene formats turned into worlds (static, beside libhphs_sim).
add_subdirectory(truth/import)
