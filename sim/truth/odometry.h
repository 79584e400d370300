// Wheel odometry with drift: what a robot believes about its own motion.
//
// The odometry motion model of Thrun, Burgard and Fox, "Probabilistic
// Robotics" (Table 5.6, sample_motion_model_odometry), with the four
// parameters AMCL's "diff" model uses:
//   alpha1  rotation noise from rotation
//   alpha2  rotation noise from translation
//   alpha3  translation noise from translation
//   alpha4  translation noise from rotation
// A true motion between two physics steps, as the wheels measure it (the
// turn d_theta and the travel along the arc's chord, so d_rot1 = d_rot2 =
// d_theta / 2; motion across the wheels is not measured), is reported as
//   d_rot1'  = d_rot1  - N(0, alpha1 d_rot1^2 + alpha2 d_trans^2)
//   d_trans' = d_trans - N(0, alpha3 d_trans^2 + alpha4 (d_rot1^2 + d_rot2^2))
//   d_rot2'  = d_rot2  - N(0, alpha1 d_rot2^2 + alpha2 d_trans^2)
// (variances, as AMCL takes them: its standard deviation is the square
// root of these sums) and integrated onto the estimate. Seeded by the
// run's seed through its own generator, so the noise sequence is the same
// on every standard library; with all alphas 0 the estimate is the truth.
#pragma once

#include <cstdint>

#include "sim/core/geometry.h"
#include "sim/core/noise.h"
#include "sim/core/scan.h"

namespace hphs {

struct OdometryOptions {
  double alpha1 = 0.0;  // rad^2 / rad^2
  double alpha2 = 0.0;  // rad^2 / m^2
  double alpha3 = 0.0;  // m^2 / m^2
  double alpha4 = 0.0;  // m^2 / rad^2
  bool enabled() const { return alpha1 > 0 || alpha2 > 0 || alpha3 > 0 || alpha4 > 0; }
};

class Odometry {
 public:
  // The estimate starts at the true start pose.
  Odometry(const OdometryOptions& options, uint64_t seed, const Pose2& start);

  // One physics step: the true pose moved from `before` to `after`.
  void step(const Pose2& before, const Pose2& after);

  // The robot's belief; mapping, planning and navigation see only this.
  const Pose2& estimate() const { return estimate_; }
  // A correction (a scan matcher's) replaces the belief, and the drift
  // since the last one starts again from zero.
  void correct(const Pose2& pose) {
    estimate_ = pose;
    heading_var_ = along_var_ = travelled_ = 0.0;
  }

  // How far the estimate may have drifted since the last correction, by
  // the model's own variances summed over the steps (what a robot knows of
  // its odometry: its configured noise model, not the truth). The position
  // term adds the heading's random walk carried over the distance driven,
  // D^2 var(heading) / 3.
  double heading_sigma_rad() const;
  double position_sigma_m() const;

 private:
  OdometryOptions options_;
  GaussianNoise noise_;
  Pose2 estimate_;
  double heading_var_ = 0.0, along_var_ = 0.0, travelled_ = 0.0;
};

// The noisy increment for one true increment (exposed for the statistical
// test): the true motion from `before` to `after` as the robot reports it,
// applied to `from`.
Pose2 apply_odometry_noise(const Pose2& from, const Pose2& before, const Pose2& after, const OdometryOptions& o,
                           GaussianNoise* noise);

}  // namespace hphs
