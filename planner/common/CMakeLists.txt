# The planner interface, the registry and plugin API, and the mechanics
# planners share (frontier cells and rules, coverage, tours, DTW, the look
# backlog, known bounds).
hphs_object_library(hphs_planner_common
  registry.cc
  frontier_cells.cc
  frontier_rules.cc
  look_backlog.cc
  coverage.cc
  tour.cc
  dtw.cc)
target_link_libraries(hphs_planner_common PUBLIC hphs_navigation hphs_mapping)
