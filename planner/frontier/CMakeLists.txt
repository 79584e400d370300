hphs_object_library(hphs_planner_frontier
  frontier_planner.cc
  registration.cc)
target_link_libraries(hphs_planner_frontier PUBLIC hphs_planner_common)
