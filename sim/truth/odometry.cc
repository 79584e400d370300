#include "sim/truth/odometry.h"

#include <cmath>

namespace hphs {

Pose2 apply_odometry_noise(const Pose2& from, const Pose2& before, const Pose2& after, const OdometryOptions& o,
                           GaussianNoise* noise) {
  const double dx = after.x - before.x, dy = after.y - before.y;
  const double trans = std::hypot(dx, dy);
  // A turn on the spot has no direction of travel: all of it is d_rot1.
  // A move backwards is a forward move with both turns flipped by pi,
  // which would inflate the rotation noise; it is folded back so that a
  // reversing robot has the noise of a driving one (as AMCL does).
  // A step shorter than a millimetre (a turn on the spot at the physics
  // rate) has no meaningful direction: its bearing is the solver's lateral
  // jitter, and as d_rot1 it would draw rotation noise of up to
  // sqrt(alpha1) pi/2 per step. It is taken as a move along the heading.
  // (AMCL never meets this: it updates only after 0.2 m or 0.5 rad.)
  double rot1 = trans < 1e-3 ? 0.0 : wrap_angle(std::atan2(dy, dx) - before.yaw);
  double signed_trans = trans;
  if (trans < 1e-3) {
    signed_trans = dx * std::cos(before.yaw) + dy * std::sin(before.yaw);
  } else if (std::fabs(rot1) > 0.5 * kPi) {
    rot1 = wrap_angle(rot1 + kPi);
    signed_trans = -trans;
  }
  const double rot2 = wrap_angle(after.yaw - before.yaw - rot1);
  // Table 5.6 with AMCL's reading of the alphas as variance weights.
  const double s_rot1 = std::sqrt(o.alpha1 * rot1 * rot1 + o.alpha2 * trans * trans);
  const double s_trans = std::sqrt(o.alpha3 * signed_trans * signed_trans + o.alpha4 * (rot1 * rot1 + rot2 * rot2));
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
  // The model's variances for this step (Table 5.6's, as above).
  const double trans = std::hypot(after.x - before.x, after.y - before.y);
  const double rot = wrap_angle(after.yaw - before.yaw);
  const OdometryOptions& o = options_;
  heading_var_ += o.alpha1 * rot * rot + 2.0 * o.alpha2 * trans * trans;
  along_var_ += o.alpha3 * trans * trans + o.alpha4 * rot * rot;
  travelled_ += trans;
}

double Odometry::heading_sigma_rad() const { return std::sqrt(heading_var_); }

double Odometry::position_sigma_m() const {
  return std::sqrt(along_var_ + travelled_ * travelled_ * heading_var_ / 3.0);
}

}  // namespace hphs
