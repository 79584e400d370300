# planner/navigation: costmap, grid searches, goal-to-wheels navigation.
# planner/common: the planner interface, the registry and plugin API, and
# the mechanics every planner shares. Then one folder per planner.
add_subdirectory(navigation)
add_subdirectory(common)

# The built-in planners: a folder each (its planner, options reader and
# registration), built by its own CMakeLists.txt as hphs_planner_<name>.
# A new built-in planner is its folder and one word here.
set(HPHS_BUILTIN_PLANNERS frontier tdle tare oracle hphs)

foreach(p ${HPHS_BUILTIN_PLANNERS})
  add_subdirectory(${p})
endforeach()

add_library(hphs_planner SHARED)
hphs_shared_library(hphs_planner planner)
target_link_libraries(hphs_planner PUBLIC hphs_sim PRIVATE hphs_navigation hphs_planner_common)
foreach(p ${HPHS_BUILTIN_PLANNERS})
  target_link_libraries(hphs_planner PRIVATE hphs_planner_${p})
endforeach()
target_link_libraries(hphs_planner PRIVATE opencv_core opencv_imgproc)
