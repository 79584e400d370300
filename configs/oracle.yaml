# --planner oracle: the omniscient reference tour. It reads the ground truth
# (no other planner does), chooses viewpoints that together see the whole
# explorable region, and drives a short tour of them with the shared
# navigation. Its distance is the yardstick of the tables' "distance / oracle"
# column: how far each planner is from knowing the map in advance. All
# values are ours. Use with:  hphs-sim run --planner oracle --config configs/oracle.yaml

oracle:
  viewpoint_spacing_m: 1.0      # lattice of candidate viewpoints on the true free space (m)
  clearance_m: 0.4              # candidates this far from true obstacles (m; the costmap's lethal 0.35 m)
  sensor_range_m: 30.0          # walls count as seen this far: the LiDAR's range (m)
  free_range_m: 10.0            # free space counts as seen this far: the mapper's trace range (m)
  rays: 360                     # rays per candidate for line of sight
  target_stride_cells: 2        # coverage elements: every n-th region cell in x and y
  cover_fraction: 0.99          # greedy set cover until this share of the coverable elements
  path_cell_m: 0.3              # grid cell of the tour's path distances (m)
  skip_unknown_fraction: 0.02   # a viewpoint is skipped once the map knows all but this share of its cells
# The tour: nearest neighbour from the start, then 2-opt and Or-opt until
# neither shortens it (planner/common/tour.h).
