#include "sim/truth/odometry.h"

#include <cmath>

namespace hphs {

namespace {

// What the wheel encoders measure of one physics step: the turn they made
// and the distance they rolled. A differential drive's step is an arc, so
// its chord runs at half the turn: d_rot1 = d_rot2 = d_theta / 2 and
// d_trans the travel along that chord, negative when reversing. Motion
// across the wheels (a push at a contact, the solver's lateral jitter) is
// not felt by them and never reaches the estimate; it is the truth's, an
// error the estimate does not know of. (Decomposing the true displacement
// instead, as AMCL does over its 0.2 m updates, made a physics step of a
// few millimetres sideways a d_rot1 near pi/2, with sqrt(alpha1) pi/2 of
// rotation noise in one step.)
struct WheelStep {
  double turn;          // d_theta (rad)
  double signed_trans;  // along the chord (m)
};

WheelStep wheel_step(const Pose2& before, const Pose2& after) {
  const double dx = after.x - before.x, dy = after.y - before.y;
  const double turn = wrap_angle(after.yaw - before.yaw);
  const double chord = before.yaw + 0.5 * turn;
  return {turn, dx * std::cos(chord) + dy * std::sin(chord)};
}

}  // namespace

Pose2 apply_odometry_noise(const Pose2& from, const Pose2& before, const Pose2& after, const OdometryOptions& o,
                           GaussianNoise* noise) {
  const WheelStep w = wheel_step(before, after);
  const double signed_trans = w.signed_trans;
  const double trans = std::fabs(signed_trans);
  const double rot1 = 0.5 * w.turn, rot2 = 0.5 * w.turn;
  // Table 5.6 with AMCL's reading of the alphas as variance weights.
  const double s_rot1 = std::sqrt(o.alpha1 * rot1 * rot1 + o.alpha2 * trans * trans);
  const double s_trans = std::sqrt(o.alpha3 * trans * trans + o.alpha4 * (rot1 * rot1 + rot2 * rot2));
  const double s_rot2 = std::sqrt(o.alpha1 * rot2 * rot2 + o.alpha2 * trans * trans);
  const double r1 = rot1 - noise->sample(s_rot1);
  const double t = signed_trans - noise->sample(s_trans);
  const double r2 = rot2 - noise->sample(s_rot2);
  Pose2 out;
  out.x = from.x + t * std::cos(from.yaw + r1);
  out.y = from.y + t * std::sin(from.yaw + r1);
  out.yaw = wrap_angle(from.yaw + r1 + r2);
  return out;
}

Odometry::Odometry(const OdometryOptions& options, uint64_t seed, const Pose2& start)
    // Its own stream, apart from the LiDAR's: the seed is mixed so that
    // turning odometry noise on does not change the range noise.
    : options_(options), noise_(seed ^ 0x9e3779b97f4a7c15ull), estimate_(start) {}

void Odometry::step(const Pose2& before, const Pose2& after) {
  if (!options_.enabled()) {
    // The paper's setting: perfect localisation, the true pose bit for bit
    // (integrating increments would drift by rounding).
    estimate_ = after;
    return;
  }
  estimate_ = apply_odometry_noise(estimate_, before, after, options_, &noise_);
  // The model's variances for this step (Table 5.6's, as above, with
  // d_rot1 = d_rot2 = d_theta / 2: the heading's error is the sum of the
  // two turns' errors).
  const WheelStep w = wheel_step(before, after);
  const double turn = w.turn, trans = std::fabs(w.signed_trans);
  const OdometryOptions& o = options_;
  heading_var_ += 0.5 * o.alpha1 * turn * turn + 2.0 * o.alpha2 * trans * trans;
  along_var_ += o.alpha3 * trans * trans + 0.5 * o.alpha4 * turn * turn;
  travelled_ += trans;
}

double Odometry::heading_sigma_rad() const { return std::sqrt(heading_var_); }

double Odometry::position_sigma_m() const {
  return std::sqrt(along_var_ + travelled_ * travelled_ * heading_var_ / 3.0);
}

}  // namespace hphs
