# Noise level "harsh": a slipping base and a cheap sensor.
#   --config configs/noise/harsh.yaml [--config configs/noise/scan_matching.yaml]
# Odometry: 2.5 x AMCL's default alphas (0.2), the spread people set for
# carpet or a skid-steer base. Range noise 0.05 m: the Slamtec RPLIDAR A2
# datasheet's accuracy of 2 % of the range at 3-5 m (1 % below 3 m).
# Faults: 0.2 deg angular jitter, 10 % dropped columns, 2 % spurious short
# returns (our choice, a dusty or glass-walled place).
odometry:
  enabled: true
  alpha1: 0.5
  alpha2: 0.5
  alpha3: 0.5
  alpha4: 0.5
lidar:
  noise_sigma_m: 0.05
sensor_faults:
  angular_noise_deg: 0.2
  dropout_fraction: 0.1
  spurious_fraction: 0.02
