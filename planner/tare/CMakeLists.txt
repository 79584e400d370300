hphs_object_library(hphs_planner_tare
  tare_planner.cc
  registration.cc)
target_link_libraries(hphs_planner_tare PUBLIC hphs_planner_common)
