#include "sim/truth/odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hphs {
namespace {

TEST(Odometry, WithoutNoiseTheEstimateIsTheTruthBitForBit) {
  Odometry odo(OdometryOptions{}, 7, {1.0, 2.0, 0.3});
  Pose2 truth{1.0, 2.0, 0.3};
  for (int i = 0; i < 5000; ++i) {
    Pose2 next{truth.x + 0.013 * std::cos(truth.yaw), truth.y + 0.013 * std::sin(truth.yaw),
               wrap_angle(truth.yaw + 0.0071)};
    odo.step(truth, next);
    truth = next;
  }
  EXPECT_EQ(odo.estimate().x, truth.x);
  EXPECT_EQ(odo.estimate().y, truth.y);
  EXPECT_EQ(odo.estimate().yaw, truth.yaw);
}

// Many increments of one true motion: their errors have mean 0 and the
// spread the model gives (a generous bound: 5 standard errors of the mean,
// 10 % on the spread).
TEST(Odometry, IncrementsHaveTheConfiguredMeanAndSpread) {
  OdometryOptions o;
  o.alpha1 = 0.05;
  o.alpha2 = 0.01;
  o.alpha3 = 0.04;
  o.alpha4 = 0.02;
  GaussianNoise noise(42);
  const Pose2 before{0, 0, 0};
  const double trans = 0.02, turn = 0.01;  // one 50 Hz step at 1 m/s and 0.5 rad/s
  const Pose2 after{trans * std::cos(0.5 * turn), trans * std::sin(0.5 * turn), turn};
  const int n = 40000;
  double sum_t = 0, sum_t2 = 0, sum_r = 0, sum_r2 = 0;
  for (int i = 0; i < n; ++i) {
    Pose2 p = apply_odometry_noise(before, before, after, o, &noise);
    const double et = std::hypot(p.x, p.y) - trans, er = wrap_angle(p.yaw - turn);
    sum_t += et;
    sum_t2 += et * et;
    sum_r += er;
    sum_r2 += er * er;
  }
  const double rot1 = 0.5 * turn, rot2 = 0.5 * turn;
  const double var_trans = o.alpha3 * trans * trans + o.alpha4 * (rot1 * rot1 + rot2 * rot2);
  // The heading error is the sum of the two turns' errors.
  const double var_rot = 2.0 * (o.alpha1 * rot1 * rot1 + o.alpha2 * trans * trans);
  const double mean_t = sum_t / n, sd_t = std::sqrt(sum_t2 / n - mean_t * mean_t);
  const double mean_r = sum_r / n, sd_r = std::sqrt(sum_r2 / n - mean_r * mean_r);
  EXPECT_LT(std::fabs(mean_t), 5.0 * std::sqrt(var_trans / n));
  EXPECT_LT(std::fabs(mean_r), 5.0 * std::sqrt(var_rot / n));
  EXPECT_NEAR(sd_t, std::sqrt(var_trans), 0.1 * std::sqrt(var_trans));
  EXPECT_NEAR(sd_r, std::sqrt(var_rot), 0.1 * std::sqrt(var_rot));
}

// A push across the wheels (a contact, the solver's lateral jitter) is
// not what encoders measure: the estimate does not move and its heading
// gains no noise. Decomposing the true displacement instead made a 3 mm
// sideways step a first turn of pi/2, with sqrt(alpha1) pi/2 of heading
// noise in one physics step.
TEST(Odometry, APushAcrossTheWheelsIsNotMeasured) {
  OdometryOptions o;
  o.alpha1 = o.alpha2 = o.alpha3 = o.alpha4 = 0.2;  // AMCL's defaults
  GaussianNoise noise(5);
  const Pose2 before{1.0, 2.0, 0.7};
  const Pose2 after{before.x - 0.003 * std::sin(before.yaw), before.y + 0.003 * std::cos(before.yaw), before.yaw};
  for (int i = 0; i < 1000; ++i) {
    const Pose2 p = apply_odometry_noise(before, before, after, o, &noise);
    EXPECT_NEAR(p.x, before.x, 1e-12);
    EXPECT_NEAR(p.y, before.y, 1e-12);
    EXPECT_NEAR(p.yaw, before.yaw, 1e-12);
  }
  // A reverse step reports a reverse travel with the driving noise.
  const Pose2 back{before.x - 0.02 * std::cos(before.yaw), before.y - 0.02 * std::sin(before.yaw), before.yaw};
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Pose2 p = apply_odometry_noise(before, before, back, o, &noise);
    sum += (p.x - before.x) * std::cos(before.yaw) + (p.y - before.y) * std::sin(before.yaw);
  }
  EXPECT_NEAR(sum / 1000.0, -0.02, 5.0 * std::sqrt(0.2) * 0.02 / std::sqrt(1000.0));
}

std::vector<Pose2> drive(uint64_t seed) {
  OdometryOptions o;
  o.alpha1 = o.alpha2 = o.alpha3 = o.alpha4 = 0.1;
  Pose2 truth{0, 0, 0};
  Odometry odo(o, seed, truth);
  std::vector<Pose2> out;
  for (int i = 0; i < 2000; ++i) {
    Pose2 next{truth.x + 0.02 * std::cos(truth.yaw), truth.y + 0.02 * std::sin(truth.yaw),
               wrap_angle(truth.yaw + 0.004)};
    odo.step(truth, next);
    truth = next;
    out.push_back(odo.estimate());
  }
  return out;
}

TEST(Odometry, TheSameSeedGivesTheSameDriftAndAnotherSeedAnother) {
  std::vector<Pose2> a = drive(3), b = drive(3), c = drive(4);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].yaw, b[i].yaw);
  }
  EXPECT_GT(std::hypot(a.back().x - c.back().x, a.back().y - c.back().y), 1e-3);
}

// The drift the robot expects (the scan matcher's prior) follows the
// model's variances: 1 m straight in 50 steps with alpha2 = 0.2 gives a
// heading variance of 50 x 2 x 0.2 x 0.02^2 = 0.008 rad^2, and the
// position one adds D^2 var / 3; a correction starts both from zero.
TEST(Odometry, ExpectedDriftFollowsTheModelAndResetsOnACorrection) {
  OdometryOptions o;
  o.alpha2 = 0.2;
  o.alpha3 = 0.1;
  Odometry odo(o, 1, Pose2{});
  for (int i = 0; i < 50; ++i) odo.step({0.02 * i, 0, 0}, {0.02 * (i + 1), 0, 0});
  EXPECT_NEAR(odo.heading_sigma_rad(), std::sqrt(0.008), 1e-9);
  EXPECT_NEAR(odo.position_sigma_m(), std::sqrt(50 * 0.1 * 0.02 * 0.02 + 0.008 / 3.0), 1e-9);
  odo.correct(odo.estimate());
  EXPECT_EQ(odo.heading_sigma_rad(), 0.0);
  EXPECT_EQ(odo.position_sigma_m(), 0.0);
}

}  // namespace
}  // namespace hphs
