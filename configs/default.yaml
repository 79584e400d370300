# hphs-sim defaults: every option of a run, with its unit. These are the
# values compiled into the program; a file given with --config overrides only
# the keys it names. Values follow the paper's simulation where it gives one
# (robot limits, 16-beam LiDAR, 0.1 m map) and the authors' published code
# where the paper is silent (mapping band, 10 m ray cap, robot radius).
#
# Keys written as comments ("# key: value  # derived = RULE") follow the robot
# and the sensor (app/derived_params.h): unless a file sets them, each is
# computed from robot.*, lidar.* and E, the effective mapping range
# min(mapper.mapping_range_m, lidar.max_range_m). For the paper's robot
# (--robot paper, the defaults) every rule gives the value shown. Robot
# presets: configs/robots/ (--robot NAME). A run's config_used.yaml lists
# every value it used, derived ones marked.

sim:
  step_hz: 50               # fixed physics step (Hz); simulated time counts ticks of 1/step_hz
  # max_time_s: 1800        # derived = max(3600 m, scene box area / 1 m) / robot.max_speed_mps;
                            #   paper robot on the paper scenes (boxes under 2500 m^2): 1800
                            #   simulated-time limit (s): the run ends "timeout"
  # stuck_timeout_s: 240    # derived = max(480 m, scene box area / 10 m) / robot.max_speed_mps;
                            #   paper robot on the paper scenes: 240
                            #   no new explorable area known for this long (s): the run ends "stuck"
  coverage_period_s: 0.5    # completion sampling period for coverage.csv and t90/t95/t99 (s)
  allow_open: false         # a scene whose free space reaches its edge (no enclosing walls) is an error
                            #   naming the gap; true runs it anyway (also: run --allow-open)

robot:
  radius_m: 0.3             # body circle (m); the costmap's robot radius in the published code
  ground_clearance_m: 0.1   # the body spans [ground_clearance_m, height_m] above the floor (m);
  height_m: 0.75            #   obstacles outside that range do not collide but are still seen
  max_speed_mps: 2.0        # the paper's local-planner speed limit (m/s)
  max_yaw_rate_dps: 90.0    # yaw-rate limit (deg/s)
  max_accel_mps2: 2.5       # linear acceleration limit (m/s^2)
  max_yaw_accel_dps2: 360.0 # yaw acceleration limit (deg/s^2)
  bumper: false             # a front bumper: a contact within +-90 deg of the heading marks its cell occupied
                            #   in the robot's map (below the LiDAR's plane, beams do not clear it); off: only
                            #   the LiDAR maps
  stall_window_s: 1.0       # stall detection: when every command for this long drove the robot forward and
                            #   its odometry moved under a fifth of that, the arc just ahead of the body
                            #   (+-60 deg) is marked occupied as the bumper marks a contact (a box under a
                            #   2-D LiDAR's plane no longer stops every path through it); summary.json counts
                            #   them as `stalls`.
                            #   Paper scenes: no run stalls, no figure moves; 0 = off (s) [ours]

lidar:
  channels: 16              # beams, evenly spread over the elevation range (VLP-16 / RS-Helios-16P)
  min_elevation_deg: -15.0  # lowest beam (deg)
  max_elevation_deg: 15.0   # highest beam (deg)
  mount_height_m: 0.75      # sensor above the floor (m)
  columns: 360              # azimuth samples per revolution
  rate_hz: 10.0             # revolutions per second (Hz); must divide sim.step_hz
  min_range_m: 0.1          # closer returns are dropped (m)
  max_range_m: 30.0         # farther surfaces give no return (m)
  noise_sigma_m: 0.008      # Gaussian range noise, seeded by --seed (m)
  band_min_m: 0.1           # the mapping band: per column the nearest return whose height lies
  band_max_m: 0.8           #   in [band_min_m, band_max_m] (m) feeds the mapper and the planners

mapper:
  resolution_m: 0.1         # cell size (m)
  hit_prob: 0.75            # inverse sensor model at a return (probability)
  miss_prob: 0.4            # ... along the ray before it (probability)
  min_prob: 0.12            # clamping bounds (probability), so the map can change its mind
  max_prob: 0.97
  free_prob: 0.35           # below: free (probability)
  occupied_prob: 0.65       # above: occupied (probability)
  # mapping_range_m: 10.0   # derived = min(10 m, lidar.max_range_m) (the published 10 m ray cap, within the sensor); paper robot: 10.0
                            #   rays are traced up to this range; a column without a return within
                            #   it is free up to it (published code: 10 m cap) (m)

navigation:
  costmap:
    # lethal_radius_m: 0.35 # derived = robot.radius_m + navigation.safety_margin_m; paper robot: 0.35
                            #   robot radius plus margin: the robot's centre never plans closer (m)
    # soft_radius_m: 0.8    # derived = max(robot.radius_m + 0.5 m, lethal_radius_m); paper robot: 0.8
                            #   beyond lethal, an extra cost decays to zero at this distance (m)
    soft_cost: 4.0          # extra cost at the lethal edge (multiples of a cell step); it keeps rising
                            #   linearly inside the lethal zone
    unknown_cost: 0.5       # extra cost of a step through unknown space (multiples of a cell step)
    # escape_radius_m: 1.0  # derived = 2 lethal_radius_m + 0.3 m (out of the lethal zone and a step); paper robot: 1.0
                            #   within this of the robot, searches may enter lethal cells the body still fits
                            #   in, so a robot that grazed into a narrow spot can leave it, but only on the
                            #   way out: each step to a cell farther from every obstacle (m)
  # lookahead_m: 1.5        # derived = max(0.5 m, 0.75 s x robot.max_speed_mps); paper robot: 1.5
                            #   pure-pursuit waypoint along the path (published code: 15 poses at 0.1 m) (m)
  # goal_tolerance_m: 0.5   # derived = robot.radius_m + 0.2 m; paper robot: 0.5
                            #   a goal this close counts as reached (m)
  # goal_snap_radius_m: 1.0 # derived = 2 lethal_radius_m + 0.3 m; paper robot: 1.0
                            #   a goal inside the inflation moves to the nearest free cell within this (m)
  replan_period_s: 1.0      # A* runs on a new goal, a blocked path, a robot off its path, and at most this
                            #   often (s) when the map changed within the soft radius of the path ahead
  periodic_replan: false    # true: A* every replan_period_s whatever changed (the policy before issue 18)
  rotate_in_place_deg: 60.0 # heading error above which the robot turns on the spot (deg)
  # stuck_window_s: 4.0     # derived = 4 stuck_distance_m / min_speed_mps (crawling, it would move 4 x that); paper robot: 4.0
                            #   moving less than stuck_distance_m within this window (s) ...
  stuck_distance_m: 0.25    # ... (m) triggers a recovery: back off, then turn
  # recovery_backoff_s: 0.8 # derived = 0.8 robot.radius_m / recovery_speed_mps (back off 0.8 body radii); paper robot: 0.8
                            #   recovery: reverse for this long (s) at recovery_speed_mps
  # recovery_speed_mps: 0.3 # derived = min(0.3 m/s, 0.5 robot.max_speed_mps); paper robot: 0.3
                            #   the back-off's reverse speed (m/s)
  # recovery_turn_s: 1.0    # derived = 90 deg / robot.max_yaw_rate_dps (a quarter turn); paper robot: 1.0
                            #   recovery: then turn on the spot for this long (s)
  max_recoveries: 2         # recoveries per goal before navigation reports it unreachable
  # progress_timeout_s: 30.0 # derived = 15 progress_distance_m / min_speed_mps; paper robot: 30.0
                            #   a goal whose planned path has not got progress_distance_m shorter
  progress_distance_m: 0.5  #   in this long is reported unreachable (s, m; move_base's patience)
  # Regulated pure pursuit with collision checking (in the spirit of Nav2's): every command's arc,
  # over arc_check_s of travel plus the stopping distance, keeps the body safety_margin_m clear of
  # every occupied map cell, or a nearer path point, a lower speed, at last a turn on the spot is taken.
  safety_margin_m: 0.05     # clearance beyond robot.radius_m the commanded arc keeps from mapped obstacles (m)
  tight_margin_m: 0.015     # where no arc keeps safety_margin_m (a passage the costmap admits, narrower than the
                            #   body plus twice the margin: a 0.8 m corridor can map 0.7 m wide), the robot drives
                            #   at min_speed_mps keeping this margin from every occupied cell's square (m)
  arc_check_s: 0.5          # the arc is checked over this much travel time, plus the stopping distance (s)
  # slow_clearance_m: 0.5   # derived = robot.radius_m + 0.2 m (the body 0.2 m from a mapped obstacle); paper robot: 0.5
                            #   with the body closer than this to a mapped obstacle the speed falls ... (m)
  # min_speed_mps: 0.25     # derived = min(0.25 m/s, 0.5 robot.max_speed_mps); paper robot: 0.25
                            #   ... linearly to this at contact (m/s)
  # regulated_radius_m: 1.0 # derived = robot.max_speed_mps^2 / 4 m/s^2 (the arc on which full speed pulls 4 m/s^2); paper robot: 1.0
                            #   on arcs tighter than this radius the speed scales with radius / this (m)
  # view_point_range_m: 9.5 # derived = 0.95 E (E: the mapping range); paper robot: 9.5
                            #   a goal no path reaches is looked at from the reachable free cell nearest by path
                            #   that sees it within this range through cells not mapped occupied, the sight
                            #   line crossing unknown cells (behind a slit, through a window); 0: off (m)
  # view_point_slack_m: 3.0 # derived = 0.3 E; paper robot: 3.0
                            #   of the view points at most this much farther by path than the nearest, the one
                            #   whose look could map the most unknown cells (a fan of rays through the goal) is
                            #   taken; 0: the nearest (m)

odometry:                   # imperfect localisation, opt-in (configs/noise/): the robot's pose estimate from wheel
                            #   odometry with drift (sim/truth/odometry.h, Probabilistic Robotics Table 5.6) is what the
                            #   mapper, planners and navigation see; physics, ground truth and metrics keep the truth
  enabled: false            # off: perfect localisation (the paper's setting)
  alpha1: 0.0               # rotation noise from rotation (variance weight; AMCL's odom_alpha1, default there 0.2)
  alpha2: 0.0               # rotation noise from translation
  alpha3: 0.0               # translation noise from translation
  alpha4: 0.0               # translation noise from rotation

scan_matching:              # scan-matching front end (sim/mapping/scan_matcher.h): each scan matched against the robot's
                            #   own map around the odometry's prediction; no loop closure. Needs odometry.enabled
  enabled: false
  linear_window_m: 0.3      # +- search window in x and y (m)
  angular_window_deg: 6.0   # +- search window in heading (deg)
  angular_step_deg: 0.5     # heading step of the search (deg)
  refine_iterations: 8      # Gauss-Newton steps after the search
  min_returns: 40           # fewer usable returns: the odometry stands
  min_score: 0.55           # a match with a lower mean occupancy probability is refused
  prior_weight: 0.1         # prior toward the odometry's prediction: cost = mean (1 - M)^2 + (k |dt| / sigma_t)^2
                            #   + (k dyaw / sigma_yaw)^2, sigmas from the odometry model since the last match; 0: the map alone
  window_sigmas: 3.0        # the windows widen to this many sigmas of the drift the odometry expects since the
                            #   last match (AMCL's default alphas at 2 m/s: 3.2 deg a scan); 0: fixed windows
  max_linear_window_m: 1.0  # ... up to +- this (m)
  max_angular_window_deg: 30.0 # ... and +- this (deg)
  max_refused_scans: 10     # a refused scan is left out of the map (the robot goes on on its odometry); after
                            #   this many in a row the prediction is mapped after all; 0: refused scans are mapped
  refine_resolution_m: 0.05 # the matcher's own map of the same scans, this fine (m): the search runs on the robot's
                            #   map, the Gauss-Newton refinement on this one (coarse to fine, as Hector SLAM); finer
                            #   than mapper.resolution_m; 0: refine on the robot's map

sensor_faults:              # LiDAR faults beyond range noise, opt-in (sim/truth/sensor_faults.h), seeded by --seed
  angular_noise_deg: 0.0    # per-column azimuth noise, standard deviation (deg)
  dropout_fraction: 0.0     # fraction of columns with no return
  spurious_fraction: 0.0    # fraction of columns with a false short return
  spurious_min_m: 0.1       # nearest a false return may be (m)

frontier_rules:             # the rule every planner applies (planner/common/frontier_rules.h): unknown space
                            #   the robot looked at, in line of sight through free cells, from several places,
                            #   without a change is no frontier (a solid obstacle's inside, a sliver in a wall)
  phantom: true             # the rule on/off
  # view_range_m: 4.0       # derived = min(0.4 E, 0.7 mapper.resolution_m x lidar.columns / 2 pi); paper robot: 4.0
                            #   looks count within this range (m)
  rays: 720                 # rays cast through the map per planner cycle
  epoch_move_m: 0.25        # the robot moved this far since the last counted look: a new look (m)
  views: 4                  # looked at this many times and still unknown: not a frontier

frontier:                   # --planner frontier (Orsulic et al. detection, Yamauchi goal choice)
  min_unknown_neighbours: 3 # a frontier cell is unknown with at least this many unknown ...
  min_free_neighbours: 3    # ... and this many free 8-neighbours
  # min_group_cells: 5      # derived = min(5, floor(2 lethal_radius_m / mapper.resolution_m) + 1); paper robot: 5
                            #   groups smaller than this are ignored (cells): a passage navigation
                            #   passes with a cell to spare shows a frontier this wide
  # group_radius_cells: 2   # derived = max(2, round(0.15 m / mapper.resolution_m)); paper robot: 2
                            #   cells this close (Chebyshev, cells) join one group; 1 = 8-connected
  blacklist_radius_m: 1.0   # frontier cells this close to a dropped goal are ignored (m)
  # progress_timeout_s: 30.0 # derived = 60 m / robot.max_speed_mps (a goal held as long as 60 m of driving); paper robot: 30.0
                            #   a goal not reached in this long is dropped (s; explore_lite's default)
  goal_check_radius_m: 0.5  # the current goal stays while a frontier cell lies this close (m)
  done_confirm_cycles: 10   # done only after this many planner cycles in a row without a goal (1 s)
  give_up_after_s: 60.0     # done once every goal for this long (100 at least) was unreachable, none reached
                            #   between: nothing left it can reach (with a drifting pose, beyond a passage
                            #   its own map closed); 0: never [ours, shared by every planner]
  look_min_gain_cells: 50   # a look (a goal no path reaches, seen from a view point) that mapped this many
                            #   cells is not blacklisted while its goal is still a frontier: behind a slit
                            #   each view maps one wedge of the room, the next is taken from elsewhere [ours]
  open_edge_min_cells: 10   # before done, a group of this many open edge cells also counts: Yamauchi's frontier
                            #   cells (a free 4-neighbour) with no occupied neighbour, where the unknown reaches
                            #   the map window's edge (planner/common/frontier_cells.h). A 3.5 m sensor maps a
                            #   door's far side as a patch whose dense cells break into groups of 3 and 4: a
                            #   TurtleBot3 Burger was declared done at 22.6 % of generated rooms world 146, with
                            #   it 99.9 %. Paper scenes, 10 seeds: 1 of 40 runs moves (7: 3, indoor 1 +4.5 m);
                            #   0 = off [ours]
