# ROBOTIS TurtleBot3 Waffle Pi with the LDS-01 (HLS-LFCD2) 2-D LiDAR.
# Sources:
#   [tb3]  ROBOTIS e-Manual, TurtleBot3 features / specifications:
#          https://emanual.robotis.com/docs/en/platform/turtlebot3/features/#specifications
#   [lds]  ROBOTIS e-Manual, LDS-01 appendix:
#          https://emanual.robotis.com/docs/en/platform/turtlebot3/appendix_lds_01/
#   [urdf] turtlebot3_description, urdf/turtlebot3_waffle_pi.urdf (ROBOTIS-GIT/turtlebot3)
#   [nav2] turtlebot3_navigation2, param/waffle_pi.yaml (ROBOTIS-GIT/turtlebot3)

robot:
  radius_m: 0.22            # [nav2] robot_radius (footprint 281 x 306 mm [tb3])
  ground_clearance_m: 0.01  # [urdf] base_joint: base_link 0.010 m above base_footprint
  height_m: 0.141           # [tb3] size 281 x 306 x 141 mm
  max_speed_mps: 0.26       # [tb3] maximum translational velocity
  max_yaw_rate_dps: 104.27  # [tb3] maximum rotational velocity 1.82 rad/s
  max_accel_mps2: 2.5       # [nav2] velocity smoother max_accel (x)
  max_yaw_accel_dps2: 183.3 # [nav2] velocity smoother max_accel (theta) 3.2 rad/s^2

lidar:                      # a 2-D LiDAR: one channel, its plane at the mount height
  channels: 1
  min_elevation_deg: 0.0
  max_elevation_deg: 0.0
  mount_height_m: 0.132     # [urdf] base_scan 0.122 m above base_link, which is 0.010 m up
  columns: 360              # [lds] angular resolution 1 deg over 360 deg
  rate_hz: 5.0              # [lds] scan rate 300 rpm
  min_range_m: 0.12         # [lds] distance range 120 to 3,500 mm
  max_range_m: 3.5
  noise_sigma_m: 0.015      # [lds] accuracy +-15 mm at 120 to 499 mm (+-5 % beyond not modelled)
  band_min_m: 0.1           # the mapping band holds the plane
  band_max_m: 0.8

mapper:
  resolution_m: 0.05        # [nav2] global and local costmap resolution 0.05 m. At 0.1 m a corridor made
                            #   for the robot (2 R + 0.2 to 0.4 m) kept one free row too few outside the
                            #   lethal zone once its walls' cells were quantised: generated hazards worlds
                            #   ended at 67 to 98 % with the corridor's far room unseen
