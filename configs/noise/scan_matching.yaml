# The scan-matching front end (sim/mapping/scan_matcher.h) on top of a noise level:
# each scan matched against the robot's own map around the odometry's
# prediction (correlative search, then Gauss-Newton), no loop closure.
scan_matching:
  enabled: true
  linear_window_m: 0.3      # +- search window in x and y (m)
  angular_window_deg: 6.0   # +- search window in heading (deg)
  angular_step_deg: 0.5     # heading step (deg)
  refine_iterations: 8      # Gauss-Newton steps
  min_returns: 40           # fewer usable returns: the odometry stands
  min_score: 0.55           # a worse mean occupancy probability: refused
  prior_weight: 0.1         # pull toward the odometry, per sigma of its drift since the last match
                            #   (0.1 measured against 0, 0.03 and 0.3 on the maze: README)
