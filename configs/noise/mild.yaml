# Noise level "mild": a well-calibrated robot on a good floor.
#   --config configs/noise/mild.yaml [--config configs/noise/scan_matching.yaml]
# Odometry: a quarter of AMCL's default alphas (odom_alpha1..4 = 0.2 in the
# ROS amcl and Nav2 amcl parameter docs), i.e. wheel odometry calibrated
# the way a UMBmark run leaves it. Range noise: the paper robot's own
# 0.008 m. No sensor faults.
odometry:
  enabled: true
  alpha1: 0.05              # rotation noise from rotation (rad^2/rad^2)
  alpha2: 0.05              # rotation noise from translation (rad^2/m^2)
  alpha3: 0.05              # translation noise from translation (m^2/m^2)
  alpha4: 0.05              # translation noise from rotation (m^2/rad^2)
lidar:
  noise_sigma_m: 0.008
