hphs_object_library(hphs_planner_tdle
  tdle_planner.cc
  registration.cc)
target_link_libraries(hphs_planner_tdle PUBLIC hphs_planner_common)
