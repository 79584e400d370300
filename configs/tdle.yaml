# --planner tdle: TDLE (Zhao et al., CASE 2023) in 2-D, every parameter with
# its unit and its source: [pub] the published implementation's facts in
# ../shared/paper/baselines.md, [ours] this project's choice where they give
# none. Use with:  hphs-sim run --planner tdle --config configs/tdle.yaml
# The robot, LiDAR, mapper and navigation are the same as every planner's
# (the published setup's 1.0 m/s speed limit is not used: one robot for all).

tdle:
  stride_m: 0.5                 # RRT step length (m) [pub]
  iterations_per_s: 150         # RRT iterations per tree per simulated second [pub]
  min_spacing_m: 0.5            # a frontier point is added only if none lies this close (m) [pub]
  max_points: 200               # at most this many points; the oldest is dropped [pub]
  max_extra_cost: 2.0           # a point on a cell whose soft costmap cost exceeds this is dropped;
                                #   lethal cells always are ("inflated cost is high") [ours: threshold]
  info_samples: 5               # the information check samples info_samples x info_samples cells ... [pub]
  info_spacing_cells: 2         # ... spaced this many cells apart [pub]
  min_unknown_samples: 5        # ... and needs at least this many unknown among them [pub]
  region_cells: 3               # regions: a fixed region_cells x region_cells grid over the known map [pub]
  region_min_points: 2          # a region takes part with at least this many points ... [pub]
  region_unknown_share: 0.5     # ... or with more than this share of its area unknown [pub: "most"]
  exact_below: 7                # every order is scored below this many regions; from it on,
                                #   nearest neighbour (the published annealing branch never runs) [pub; ours]
  ig_radius_m: 1.0              # IG counts the points within +-this of a candidate (m) [pub]
  resend_period_s: 0.7          # the goal is re-sent this often (s) [pub]; it is kept while still a
                                #   frontier point and re-chosen once reached, unreachable or dropped [ours]
  regrow_wait_s: 5.0            # a goal the filter dropped (seen) in a region that still holds frontier
                                #   cells (the sweep's groups, no phantom) waits up to this long (s) for
                                #   the trees to give that region region_min_points points again before a
                                #   target is chosen: the trees lag the map, and a target chosen at once
                                #   lies elsewhere and is kept until seen (a TurtleBot3 in a maze: 16 m
                                #   legs between two corridors, each seen 3 m further per visit) [ours]
  blacklist_radius_m: 0.5       # points this close to a goal found unreachable, or reached twice while
                                #   still a frontier, are dropped (m) [ours]
  idle_done_s: 20.0             # done once no point of the trees has been left for this long (s) and a
                                #   sweep of the map's frontier cells (groups of the frontier baseline's
                                #   size, no phantom, none near a cell swept before) finds none; from then
                                #   on the sweeps follow one another, the cell nearest by path first, else
                                #   the nearest in a line; each is tried once and looked at through an
                                #   opening if no path reaches it. A tree point no path reaches (behind
                                #   a slit) is dropped before it is a target, and kept for a look: when
                                #   the sweep finds no cell, the kept point whose view point is nearest
                                #   by path (and whose place still borders unknown space) is swept
                                #   instead (behind a slit the mouth's group is smaller than the sweep's
                                #   minimum, and the room's frontier cells border walls no path reaches)
                                #   [ours: random trees can miss a corridor for 20 s]
  give_up_after_s: 60.0         # done once every goal for this long (100 at least) was unreachable, none reached
                                #   between (planner/common/goal_tracker.h); 0: never [ours, every planner]
  # sweep_min_group_cells: 5     # derived = frontier.min_group_cells's rule; paper robot: 5
  # sweep_group_radius_cells: 2  # derived = frontier.group_radius_cells's rule; paper robot: 2
                                #   (the sweep's frontier cells group as the frontier baseline's) [ours]
  sweep_min_gain_cells: 50      # a swept goal reached that maps fewer new cells than this and leaves
                                #   its cell open is a strike (one no view point reached is none) ... [ours]
  max_sweep_strikes: 3          # ... and after this many strikes in a row the sweeps stop [ours]
  seed: 1                       # the trees' random sampling [ours]
