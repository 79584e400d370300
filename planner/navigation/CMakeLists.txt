# Shared by every planner and the closed loop: costmap, searches, navigation.
hphs_object_library(hphs_navigation
  costmap.cc
  grid_search.cc
  navigation.cc)
target_link_libraries(hphs_navigation PUBLIC hphs_core)
