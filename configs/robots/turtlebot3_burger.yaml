# ROBOTIS TurtleBot3 Burger with the LDS-01 (HLS-LFCD2) 2-D LiDAR: the robot of
# Explore-Bench and of most 2-D exploration work on ROS.
# Sources:
#   [tb3]  ROBOTIS e-Manual, TurtleBot3 features / specifications:
#          https://emanual.robotis.com/docs/en/platform/turtlebot3/features/#specifications
#   [lds]  ROBOTIS e-Manual, LDS-01 appendix:
#          https://emanual.robotis.com/docs/en/platform/turtlebot3/appendix_lds_01/
#   [urdf] turtlebot3_description, urdf/turtlebot3_burger.urdf (ROBOTIS-GIT/turtlebot3)
#   [nav2] turtlebot3_navigation2, param/burger.yaml (ROBOTIS-GIT/turtlebot3)
# Navigation, planner and oracle values follow from these (app/derived_params.h;
# a run's config_used.yaml lists them).

robot:
  radius_m: 0.105           # [nav2] robot_radius (footprint 138 x 178 mm [tb3])
  ground_clearance_m: 0.01  # [urdf] base_joint: base_link 0.010 m above base_footprint
  height_m: 0.192           # [tb3] size 138 x 178 x 192 mm
  max_speed_mps: 0.22       # [tb3] maximum translational velocity
  max_yaw_rate_dps: 162.72  # [tb3] maximum rotational velocity 2.84 rad/s
  max_accel_mps2: 2.5       # [nav2] velocity smoother max_accel (x)
  max_yaw_accel_dps2: 183.3 # [nav2] velocity smoother max_accel (theta) 3.2 rad/s^2

lidar:                      # a 2-D LiDAR: one channel, its plane at the mount height
  channels: 1
  min_elevation_deg: 0.0    # one horizontal plane
  max_elevation_deg: 0.0
  mount_height_m: 0.182     # [urdf] base_scan 0.172 m above base_link, which is 0.010 m up
  columns: 360              # [lds] angular resolution 1 deg over 360 deg
  rate_hz: 5.0              # [lds] scan rate 300 rpm
  min_range_m: 0.12         # [lds] distance range 120 to 3,500 mm
  max_range_m: 3.5
  noise_sigma_m: 0.015      # [lds] accuracy +-15 mm at 120 to 499 mm (its +-5 % beyond is not modelled:
                            #   the noise model is one sigma at every range)
  band_min_m: 0.1           # the mapping band holds the plane (a 2-D LiDAR sees nothing else)
  band_max_m: 0.8

mapper:
  resolution_m: 0.05        # [nav2] global and local costmap resolution 0.05 m. At 0.1 m a corridor made
                            #   for the robot (2 R + 0.2 to 0.4 m) kept one free row too few outside the
                            #   lethal zone once its walls' cells were quantised: generated hazards worlds
                            #   ended at 67 to 98 % with the corridor's far room unseen
