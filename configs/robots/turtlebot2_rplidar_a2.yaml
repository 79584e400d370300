# TurtleBot2 (Yujin Kobuki base) with a Slamtec RPLIDAR A2 2-D LiDAR: the
# platform of many 2-D frontier-exploration papers and of explore_lite's and
# rrt_exploration's demonstrations.
# Sources:
#   [kobuki] Yujin Robot, Kobuki specifications: http://kobuki.yujinrobot.com/about2/
#   [tb2]    TurtleBot2 specifications: https://www.turtlebot.com/turtlebot2/
#   [a2]     Slamtec RPLIDAR A2 datasheet (LD208): https://www.slamtec.com/en/Lidar/A2Spec
#   [gmap]   ROS gmapping (slam_gmapping), parameter ~delta: http://wiki.ros.org/gmapping

robot:
  radius_m: 0.176           # [kobuki] diameter 351.5 mm
  ground_clearance_m: 0.015 # [kobuki] ground clearance 15 mm
  height_m: 0.42            # [tb2] height 420 mm with its plates
  max_speed_mps: 0.7        # [kobuki] maximum translational velocity 70 cm/s
  max_yaw_rate_dps: 180.0   # [kobuki] maximum rotational velocity 180 deg/s
  max_accel_mps2: 1.0       # ours (kobuki_velocity_smoother's default accel_lim_v 1.0 m/s^2)
  max_yaw_accel_dps2: 360.0 # ours
  bumper: true              # [kobuki] three bumpers (left, centre, right) at the front

lidar:                      # a 2-D LiDAR: one channel, its plane at the mount height
  channels: 1
  min_elevation_deg: 0.0
  max_elevation_deg: 0.0
  mount_height_m: 0.3       # ours: on the middle plate (installations vary)
  columns: 400              # [a2] 0.9 deg angular resolution at 10 Hz
  rate_hz: 10.0             # [a2] 5 to 15 Hz, typical 10 Hz
  min_range_m: 0.15         # [a2] distance range 0.15 to 12 m (A2M8)
  max_range_m: 12.0
  noise_sigma_m: 0.01       # [a2] accuracy 1 % of the range at up to 3 m, taken at 1 m
  band_min_m: 0.1           # the mapping band holds the plane
  band_max_m: 0.8

mapper:
  resolution_m: 0.05        # [gmap] gmapping's map resolution (delta), 0.05 m by default. At 0.1 m a corridor made
                            #   for the robot (2 R + 0.2 to 0.4 m) kept one free row too few outside the
                            #   lethal zone once its walls' cells were quantised: generated hazards worlds
                            #   ended at 67 to 98 % with the corridor's far room unseen
