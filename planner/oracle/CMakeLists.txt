hphs_object_library(hphs_planner_oracle
  oracle_planner.cc
  registration.cc)
target_link_libraries(hphs_planner_oracle PUBLIC hphs_planner_common hphs_truth)
