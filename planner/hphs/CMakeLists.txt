hphs_object_library(hphs_planner_hphs
  sampling.cc
  arrangement.cc
  path_field.cc
  hphs_planner.cc
  registration.cc)
target_link_libraries(hphs_planner_hphs PUBLIC hphs_planner_common)
# OpenCV's Canny and contours for the image frontiers (sampling.cc).
target_include_directories(hphs_planner_hphs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
