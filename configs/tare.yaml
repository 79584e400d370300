# --planner tare: TARE (Cao et al., RSS 2021) reduced to 2-D, every
# parameter with its unit and its source: [pub] the published
# implementation's facts in ../shared/paper/baselines.md, [ours] this
# project's choice. Use with:  hphs-sim run --planner tare --config configs/tare.yaml
# Targets are surface cells (occupied, bordering known free, not yet seen from
# within coverage_range_m) and dense frontier cells, one per 2 x 2 block. A
# viewpoint sees a target along a line that crosses no occupied cell: unknown
# cells do not occlude [pub: coverage is occluded by the surfaces seen]. The
# global tour takes each EXPLORING subspace's targets outside the local
# horizon, also when the subspace's centre lies inside it [ours].

tare:
  cell_m: 6.0                   # global subspace cell (m) [pub: about 6 m indoors]
  covered_max_targets: 3        # a subspace with at most this many targets is COVERED [ours]
  # horizon_m: 20.0             # derived = 2 E; paper robot: 20.0
                                #   side of the square local horizon around the robot (m)
                                #   [ours: the facts say about 5 x 5 cells; 20 m keeps a replan near 10 ms]
  viewpoint_spacing_m: 0.6      # lattice of local viewpoints (m) [pub]; a lattice point inside the
                                #   inflation moves to the nearest traversable cell within half a spacing
                                #   [ours: a corridor one traversable cell wide falls between points]
  # coverage_range_m: 10.0      # derived = E; paper robot: 10.0
                                #   a viewpoint covers targets in line of sight this close (m)
                                #   [ours: the mapper's free-space trace range]
  min_view_gain: 3              # a viewpoint must cover at least this many targets [ours: "enough new surface"]
  top_k: 3                      # randomised greedy cover picks among the top_k by gain [pub]
  cover_rounds: 10              # covers + local tours tried; the shortest tour is kept [pub]
  replan_period_s: 1.0          # the local and global plans are redone this often while the viewpoint's
                                #   targets are still open (s) [ours]
  blacklist_radius_m: 0.5       # targets this close to a goal found unreachable are dropped (m) [ours]
  give_up_after_s: 60.0         # done once every goal for this long (100 at least) was unreachable, none reached
                                #   between (planner/common/goal_tracker.h); 0: never [ours, every planner]
  look_at_unreachable: true     # before "done" while targets are left that no viewpoint covers, each is
                                #   looked at once from a view point (behind a slit) [ours, as HPHS]
  look_min_gain_cells: 50       # a look that maps fewer new cells than this is a strike ...
  look_max_strikes: 3           # ... and this many in a row end the looks [ours]
  look_max_distance_m: 1.0e9   # targets farther than this from the robot are not looked at (m): no limit,
                                #   as HPHS's. At 0.5 E (the last round) the looks skipped the room behind a
                                #   hazards world's slit whenever the robot ended farther from it [ours]
  seed: 1                       # the randomised cover [ours]
# Distances: the robot's legs by path distance over the known free space
# (Dijkstra on the costmap), the other legs Euclidean; the facts' roadmap of
# visited poses is not built [ours].
