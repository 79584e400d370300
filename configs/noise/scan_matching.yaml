# The scan-matching front end (sim/mapping/scan_matcher.h) on top of a noise level:
# each scan matched against the robot's own map around the odometry's
# prediction (correlative search, then Gauss-Newton), no loop closure.
scan_matching:
  enabled: true
  linear_window_m: 0.3      # +- search window in x and y (m), at least
  angular_window_deg: 6.0   # +- search window in heading (deg), at least
  window_sigmas: 3.0        # both widen to 3 sigmas of the drift the odometry expects since the last match
  max_linear_window_m: 1.0  #   up to +-1 m
  max_angular_window_deg: 30.0 # and +-30 deg
  max_refused_scans: 10     # a refused scan is left out of the map, up to this many in a row
  refine_resolution_m: 0.05 # refined on the matcher's own 0.05 m map (README: a bias of 0.7-2.3 cm and
                            #   0.06-0.25 deg on the 0.1 m map alone)
  angular_step_deg: 0.5     # heading step (deg)
  refine_iterations: 8      # Gauss-Newton steps
  min_returns: 40           # fewer usable returns: the odometry stands
  min_score: 0.55           # a worse mean occupancy probability: refused
  prior_weight: 0.1         # pull toward the odometry, per sigma of its drift since the last match
                            #   (0.1 measured against 0, 0.03 and 0.3 on the maze: README)
