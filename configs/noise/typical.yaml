# Noise level "typical": what a robot out of the box is set up for.
#   --config configs/noise/typical.yaml [--config configs/noise/scan_matching.yaml]
# Odometry: AMCL's default alphas (odom_alpha1..4 = 0.2, ROS amcl wiki and
# Nav2 amcl parameters), which ROS users leave as they are for a
# differential-drive base. Range noise 0.03 m: the Velodyne VLP-16
# datasheet's "range accuracy up to +-3 cm (typical)", the same as the
# Hokuyo UTM-30LX's +-30 mm (0.1-10 m). Faults: per-column angular jitter
# of 0.05 deg (a fraction of the VLP-16's 0.1-0.4 deg azimuth resolution),
# 2 % of columns without a return (glass, black surfaces), 0.5 % spurious
# short returns. The fault rates are our choice, not a datasheet's.
odometry:
  enabled: true
  alpha1: 0.2
  alpha2: 0.2
  alpha3: 0.2
  alpha4: 0.2
lidar:
  noise_sigma_m: 0.03
sensor_faults:
  angular_noise_deg: 0.05
  dropout_fraction: 0.02
  spurious_fraction: 0.005
