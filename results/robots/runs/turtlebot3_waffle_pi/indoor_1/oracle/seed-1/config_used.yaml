# The values this run used (hphs-sim run): every option, those derived from the robot
# and the sensor marked with their rule (app/derived_params.h). Loads as a --config file.
# robot: turtlebot3_waffle_pi (/tmp/s27/src/configs/robots/turtlebot3_waffle_pi.yaml)
# config: /tmp/s27/src/configs/oracle.yaml
sim:
  step_hz: 50
  max_time_s: 13846.153846153846            # derived = max(3600 m, scene box area / 1 m) / robot.max_speed_mps
  stuck_timeout_s: 1846.1538461538462       # derived = max(480 m, scene box area / 10 m) / robot.max_speed_mps
  coverage_period_s: 0.5
  allow_open: false
robot:
  radius_m: 0.22
  ground_clearance_m: 0.01
  bumper: false
  stall_window_s: 1
  height_m: 0.141
  max_speed_mps: 0.26
  max_yaw_rate_dps: 104.27
  max_accel_mps2: 2.5
  max_yaw_accel_dps2: 183.3
lidar:
  channels: 1
  min_elevation_deg: 0
  max_elevation_deg: 0
  mount_height_m: 0.132
  columns: 360
  rate_hz: 5
  min_range_m: 0.12
  max_range_m: 3.5
  noise_sigma_m: 0.015
  band_min_m: 0.1
  band_max_m: 0.8
mapper:
  resolution_m: 0.05
  hit_prob: 0.75
  miss_prob: 0.4
  min_prob: 0.12
  max_prob: 0.97
  free_prob: 0.35
  occupied_prob: 0.65
  mapping_range_m: 3.5                      # derived = min(10 m, lidar.max_range_m) (the published 10 m ray cap, within the sensor)
navigation:
  costmap:
    lethal_radius_m: 0.27                   # derived = robot.radius_m + navigation.safety_margin_m
    soft_radius_m: 0.72                     # derived = max(robot.radius_m + 0.5 m, lethal_radius_m)
    soft_cost: 4
    unknown_cost: 0.5
    escape_radius_m: 0.8400000000000001     # derived = 2 lethal_radius_m + 0.3 m (out of the lethal zone and a step)
  lookahead_m: 0.5                          # derived = max(0.5 m, 0.75 s x robot.max_speed_mps)
  goal_tolerance_m: 0.42000000000000004     # derived = robot.radius_m + 0.2 m
  goal_snap_radius_m: 0.8400000000000001    # derived = 2 lethal_radius_m + 0.3 m
  replan_period_s: 1
  periodic_replan: false
  rotate_in_place_deg: 60
  stuck_window_s: 7.692307692307692         # derived = 4 stuck_distance_m / min_speed_mps (crawling, it would move 4 x that)
  stuck_distance_m: 0.25
  recovery_backoff_s: 1.353846153846154     # derived = 0.8 robot.radius_m / recovery_speed_mps (back off 0.8 body radii)
  recovery_speed_mps: 0.13                  # derived = min(0.3 m/s, 0.5 robot.max_speed_mps)
  recovery_turn_s: 0.8631437613887024       # derived = 90 deg / robot.max_yaw_rate_dps (a quarter turn)
  max_recoveries: 2
  progress_timeout_s: 57.69230769230769     # derived = 15 progress_distance_m / min_speed_mps
  progress_distance_m: 0.5
  safety_margin_m: 0.05
  tight_margin_m: 0.015
  arc_check_s: 0.5
  slow_clearance_m: 0.42000000000000004     # derived = robot.radius_m + 0.2 m (the body 0.2 m from a mapped obstacle)
  min_speed_mps: 0.13                       # derived = min(0.25 m/s, 0.5 robot.max_speed_mps)
  regulated_radius_m: 0.016900000000000002  # derived = robot.max_speed_mps^2 / 4 m/s^2 (the arc on which full speed pulls 4 m/s^2)
  view_point_range_m: 3.3249999999999997    # derived = 0.95 E
  view_point_slack_m: 1.05                  # derived = 0.3 E
odometry:
  enabled: false
  alpha1: 0
  alpha2: 0
  alpha3: 0
  alpha4: 0
scan_matching:
  enabled: false
  linear_window_m: 0.3
  angular_window_deg: 6
  window_sigmas: 3
  max_linear_window_m: 1
  max_angular_window_deg: 30
  angular_step_deg: 0.5
  refine_iterations: 8
  min_returns: 40
  min_score: 0.55
  prior_weight: 0.1
  max_refused_scans: 10
  refine_resolution_m: 0.05
sensor_faults:
  angular_noise_deg: 0
  dropout_fraction: 0
  spurious_fraction: 0
  spurious_min_m: 0.1
frontier_rules:
  phantom: true
  view_range_m: 1.4000000000000001          # derived = min(0.4 E, 0.7 mapper.resolution_m x lidar.columns / 2 pi)
  rays: 720
  epoch_move_m: 0.25
  views: 4
hphs:
  lidar_sampling: true
  image_sampling: true
  subregions: true
  path_distances: true
  path_cell_factor: 3
  path_period_s: 0.5
  lidar:
    slice_half_height_m: 0.2
    min_range_m: 0.24                       # derived = 2 lidar.min_range_m
    max_range_m: 3.5                        # derived = E (range cap; open-sector points lie here)
    bins: 360                               # derived = min(360, lidar.columns) (no bin without a column)
    r_gap_m: 0.42                           # derived = 0.12 E
    theta_inf_bins: 15                      # derived = max(1, round(15 deg in bins))
    open_sector_half_fov_deg: 90
    surface_tolerance_m: 0.1
  image:
    window_half_m: 3.5                      # derived = min(4 m, E) (d_s)
    global_window_half_m: 50
    obstacle_grow_px: 5
  filter:
    window_half_m: 0.3
    min_unknown_fraction: 0.2
    max_unknown_fraction: 0.9
    max_occupied_fraction: 0.3
    obstacle_clearance_m: 0.1
    dedup_gap_m: 0.3
    dedup_open_sector_m: 0.7000000000000001 # derived = 0.2 E
    dedup_image_m: 0.5
    dedup_any_m: 0.525                      # derived = 0.15 E
    fov_radius_m: 0.875                     # derived = 0.25 E
    visited_radius_m: 0.525                 # derived = 0.15 E
    visited_goal_radius_m: 0.525            # derived = 0.15 E
    min_sample_distance_m: 0.7000000000000001 # derived = 0.2 E
    recheck_half_m: 0.44                    # derived = 2 robot.radius_m
    recheck_max_occupied: 4                 # derived = max(1, round(5 recheck_half_m / 0.6 m))
    recheck_min_unknown: 1
    unreachable_radius_m: 0.5
    revisit_radius_m: 0.525                 # derived = 0.15 E
    revisit_failed_searches: false
    fov_sensor_model: true
    fov_min_range_m: 0
    drop_unreachable: false
  subregion:
    initial_cells: 3
    max_cell_size_m: 10
    lambda1: 0.1
    lambda2: 0.3
    lambda3: 3
    exact_count: 5
    tour: false
    distance: euclidean
  selection:
    tau1: 0.8
    tau2: 0.1
    tau3: 0.1
    kernel_m: 3.5                           # derived = min(4 m, E) (k)
    s_occupied: 1
    s_free: 3
    s_unknown: 5
    switch_margin: 0.1
    min_commit_s: 2.6923076923076925        # derived = 0.2 E / robot.max_speed_mps
    dense_check_min_cells: 14               # derived = round(max(0.7 m, 0.1 E) / mapper.resolution_m)
    dense_group_radius_cells: 6             # derived = max(1, round(0.3 m / mapper.resolution_m))
    dense_check_open_edges: true
    dense_passage_min_cells: 6              # derived = floor(lethal_radius_m / mapper.resolution_m) + 1
    done_confirm_cycles: 10
    give_up_after_s: 60
    look_at_unreachable: true
    look_min_gain_cells: 50
    look_max_strikes: 3
    look_max_distance_m: 1e+09
frontier:
  min_unknown_neighbours: 3
  min_free_neighbours: 3
  min_group_cells: 5                        # derived = min(5, floor(2 lethal_radius_m / mapper.resolution_m) + 1)
  group_radius_cells: 3                     # derived = max(2, round(0.15 m / mapper.resolution_m))
  blacklist_radius_m: 1
  progress_timeout_s: 230.76923076923077    # derived = 60 m / robot.max_speed_mps (a goal held as long as 60 m of driving)
  goal_check_radius_m: 0.5
  done_confirm_cycles: 10
  give_up_after_s: 60
  look_min_gain_cells: 50
  open_edge_min_cells: 10
tdle:
  stride_m: 0.5
  iterations_per_s: 150
  min_spacing_m: 0.5
  max_points: 200
  max_extra_cost: 2
  info_samples: 5
  info_spacing_cells: 2
  min_unknown_samples: 5
  region_cells: 3
  region_min_points: 2
  region_unknown_share: 0.5
  exact_below: 7
  ig_radius_m: 1
  resend_period_s: 0.7
  blacklist_radius_m: 0.5
  idle_done_s: 20
  give_up_after_s: 60
  sweep_min_gain_cells: 50
  max_sweep_strikes: 3
  seed: 1
tare:
  cell_m: 6
  covered_max_targets: 3
  horizon_m: 7                              # derived = 2 E
  viewpoint_spacing_m: 0.6
  coverage_range_m: 3.5                     # derived = E
  min_view_gain: 3
  top_k: 3
  cover_rounds: 10
  replan_period_s: 1
  blacklist_radius_m: 0.5
  look_at_unreachable: true
  give_up_after_s: 60
  look_min_gain_cells: 50
  look_max_strikes: 3
  look_max_distance_m: 1e+09
  seed: 1
oracle:
  viewpoint_spacing_m: 1
  clearance_m: 0.4
  sensor_range_m: 3.5                       # derived = E
  free_range_m: 3.5                         # derived = E
  rays: 360                                 # derived = min(360, lidar.columns)
  target_stride_cells: 2
  cover_fraction: 0.95
  path_cell_m: 0.3
  skip_unknown_fraction: 0.02
  min_gain_cells: 20
  finish_completion: 0.99
  max_unreachable: 2
  max_close_looks: 40
  viewpoint_tolerance_m: 0.15
