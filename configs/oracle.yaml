# --planner oracle: the omniscient reference tour. It reads the ground truth
# (no other planner does), chooses viewpoints that together see the
# observable region (what a robot of this size and sensor could ever map),
# and drives a short tour of them with the shared navigation. A viewpoint
# whose view the robot's map already knows is skipped; the cover is
# re-planned from the robot's map when a viewpoint is unreachable or the
# tour is used up (re-planning at every viewpoint reached or skipped made
# the tour longer on three of the four scenes). Its distance is the
# yardstick of the tables' "distance / oracle" column: how far each planner
# is from knowing the map in advance.
# All values are ours. Its ranges come from the sensor (derived, see below)
# and its clearance from navigation's costmap
# (navigation.costmap.lethal_radius_m). Use with:
#   hphs-sim run --planner oracle --config configs/oracle.yaml

oracle:
  viewpoint_spacing_m: 1.0      # one candidate viewpoint per block of this side (m)
  # sensor_range_m: 10.0        # derived = E (mapper.mapping_range_m capped by lidar.max_range_m); paper robot: 10.0
                                #   line of sight of a viewpoint reaches this far (m)
  # free_range_m: 10.0          # derived = E; paper robot: 10.0
                                #   free space is seen this far (m)
  # rays: 360                   # derived = min(360, lidar.columns); paper robot: 360
                                #   rays per candidate for line of sight
  cover_fraction: 0.95          # each greedy cover stops at this share of the coverable unknown cells (what it sees on the way does the rest)
  path_cell_m: 0.3              # grid cell of the tour's path distances (m)
  skip_unknown_fraction: 0.02   # unused: a viewpoint is skipped once it sees fewer than min_gain_cells unknown cells
  min_gain_cells: 20            # a viewpoint must see this many unknown cells to be chosen
  finish_completion: 0.99       # done only when the map knows this share of the observable region
  max_unreachable: 2            # navigation's unreachable reports before a viewpoint is dropped
  max_close_looks: 40           # the last resort, when no viewpoint's predicted view adds a cell and the map
                                #   still misses part of the observable region (cells the predicted sight
                                #   lines cross but the LiDAR's columns, from the exact pose, missed): looks
                                #   at the free map cell beside the most unknown observable cells within
                                #   1 m (the nearest of equal counts) from a view point navigation picks on
                                #   the robot's map, each place (0.6 m) once, at most this many; 0: none
                                #   (the run ends stuck)
  viewpoint_tolerance_m: 0.15   # a viewpoint counts as reached this close, not within navigation.goal_tolerance_m
                                #   (0.5 m for the paper's robot): the cover predicts each view from the
                                #   viewpoint's own cell, and a view through a slit changes within centimetres.
                                #   Paper robot, generated hazards world 39 (a room seen only through a 0.41 m
                                #   slit): stuck at 98.6 % after 516 m with 0.5 m, complete after 69 m with
                                #   0.15 m; paper scenes, 10 seeds: 5364 -> 5386 m in all (m) [ours]
# The tour: nearest neighbour from the robot, then 2-opt and Or-opt until
# neither shortens it (planner/common/tour.h).
