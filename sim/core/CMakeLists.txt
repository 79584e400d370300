# The small core every other folder uses: geometry, occupancy grid, ray tree, scan,
# noise, errors, the strict YAML reader and the atomic file writer.
hphs_object_library(hphs_core
  yaml_reader.cc
  file_io.cc
  occupancy_grid.cc
  ray_tree.cc
  noise.cc)
target_link_libraries(hphs_core PUBLIC yaml-cpp)
