#include "sim/mapping/scan_matcher.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/physics.h"
#include "test_util.h"

namespace hphs {
namespace {

// A room with furniture that breaks its symmetry, mapped from a known pose.
struct MappedRoom {
  World world;
  Mapper mapper{MapperOptions{}};
  MappedRoom() : world(test::square_room(4.0)) {
    world.primitives.push_back(test::box(1.0, 1.5, 2.0, 2.2));
    world.primitives.push_back(test::box(-2.5, -1.0, -2.0, 0.5));
    Primitive pillar;
    pillar.type = PrimitiveType::kCylinder;
    pillar.center = {1.5, -2.0};
    pillar.radius = 0.3;
    pillar.z_max = 2.0;
    world.primitives.push_back(pillar);
  }
  // Maps ten scans taken at `truth` and returns an eleventh (new noise).
  Scan map_from(const Pose2& truth) {
    Physics physics(world, RobotOptions{}, 0.02);
    Lidar lidar(LidarOptions{}, 1);
    Scan scan;
    for (int i = 0; i < 10; ++i) {
      lidar.scan(physics, truth, &scan);
      mapper.insert(scan);
    }
    lidar.scan(physics, truth, &scan);
    return scan;
  }
};

TEST(ScanMatcher, RecoversAKnownOffsetOnAMappedRoom) {
  MappedRoom room;
  const Pose2 truth{0.2, -0.3, 0.4};
  const Scan scan = room.map_from(truth);
  const Pose2 prediction{truth.x + 0.17, truth.y - 0.12, truth.yaw + deg_to_rad(3.0)};
  // The odometry says it may be that far off: its prior does not hold the
  // match back.
  ScanMatcherOptions o;
  o.position_sigma_m = 0.2;
  o.heading_sigma_rad = deg_to_rad(3.0);
  ScanMatch m = match_scan(room.mapper.grid(), scan, prediction, o);
  ASSERT_TRUE(m.ok) << m.score;
  EXPECT_LT(std::hypot(m.pose.x - truth.x, m.pose.y - truth.y), 0.03);
  EXPECT_LT(std::fabs(rad_to_deg(wrap_angle(m.pose.yaw - truth.yaw))), 0.5);
  EXPECT_GT(m.score, 0.8);
}

// Where the odometry is sure of itself (a small sigma since the last
// match) the prior outweighs the map: the match stays near the prediction.
// Without the prior the same scan moves the pose to the map's fit.
TEST(ScanMatcher, TheOdometryPriorHoldsTheMatchNearThePrediction) {
  MappedRoom room;
  const Pose2 truth{0.2, -0.3, 0.4};
  const Scan scan = room.map_from(truth);
  const Pose2 prediction{truth.x + 0.15, truth.y, truth.yaw};
  ScanMatcherOptions o;
  o.position_sigma_m = 0.01;
  o.heading_sigma_rad = deg_to_rad(0.25);
  o.prior_weight = 1.0;
  const ScanMatch held = match_scan(room.mapper.grid(), scan, prediction, o);
  EXPECT_LT(distance(held.pose.position(), prediction.position()), 0.03);
  o.prior_weight = 0.0;
  const ScanMatch free = match_scan(room.mapper.grid(), scan, prediction, o);
  EXPECT_LT(distance(free.pose.position(), truth.position()), 0.03);
}

// A prediction 11 deg off (one scan of AMCL's default alphas at 2 m/s,
// 3.4 sigma): the fixed +-6 deg window cannot hold the fit and the match is
// refused or wrong; widened to three sigmas of the drift the odometry
// expects (4.5 deg: +-13.5 deg) it finds the truth.
TEST(ScanMatcher, TheWindowWidensWithTheDriftTheOdometryExpects) {
  MappedRoom room;
  const Pose2 truth{0.2, -0.3, 0.4};
  const Scan scan = room.map_from(truth);
  const Pose2 prediction{truth.x + 0.05, truth.y - 0.04, truth.yaw + deg_to_rad(11.0)};
  ScanMatcherOptions o;
  o.position_sigma_m = 0.1;
  o.heading_sigma_rad = deg_to_rad(4.5);
  o.window_sigmas = 0.0;  // the fixed windows
  const ScanMatch fixed = match_scan(room.mapper.grid(), scan, prediction, o);
  EXPECT_FALSE(fixed.ok && std::fabs(rad_to_deg(wrap_angle(fixed.pose.yaw - truth.yaw))) < 0.5) << fixed.score;
  o.window_sigmas = 3.0;
  const ScanMatch wide = match_scan(room.mapper.grid(), scan, prediction, o);
  ASSERT_TRUE(wide.ok) << wide.score;
  EXPECT_LT(distance(wide.pose.position(), truth.position()), 0.03);
  EXPECT_LT(std::fabs(rad_to_deg(wrap_angle(wide.pose.yaw - truth.yaw))), 0.5);
}

// The search lands on the robot's 0.1 m lattice and the refinement on a
// 0.1 m map keeps part of that quantisation; refined on a 0.05 m map of the
// same scans (what a run does, scan_matching.refine_resolution_m) the
// matches of scans taken all over the room come closer to the truth.
TEST(ScanMatcher, RefinedOnAFinerMapTheMatchComesCloserToTheTruth) {
  MappedRoom room;
  MapperOptions fo;
  fo.resolution_m = 0.05;
  Mapper fine(fo);
  Physics physics(room.world, RobotOptions{}, 0.02);
  Lidar lidar(LidarOptions{}, 1);
  Scan scan;
  for (int i = 0; i < 20; ++i) {
    const Pose2 p{-0.5 + 0.05 * i, -0.5 + 0.03 * i, 0.1 * i};
    lidar.scan(physics, p, &scan);
    room.mapper.insert(scan);
    fine.insert(scan);
  }
  ScanMatcherOptions o;
  o.position_sigma_m = 0.05;
  o.heading_sigma_rad = deg_to_rad(2.0);
  double coarse_err = 0.0, fine_err = 0.0, coarse_yaw = 0.0, fine_yaw = 0.0;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    // Poses within the mapped stretch, predictions off by up to 7 cm and 2 deg.
    const Pose2 truth{-0.45 + 0.023 * i, -0.48 + 0.0137 * i, 0.05 * i};
    lidar.scan(physics, truth, &scan);
    const Pose2 pred{truth.x + 0.07 * std::sin(1.3 * i), truth.y + 0.07 * std::cos(0.7 * i),
                     truth.yaw + deg_to_rad(2.0 * std::sin(2.1 * i))};
    const ScanMatch a = match_scan(room.mapper.grid(), scan, pred, o);
    const ScanMatch b = match_scan(room.mapper.grid(), scan, pred, o, &fine.grid());
    ASSERT_TRUE(a.ok && b.ok) << i;
    coarse_err += distance(a.pose.position(), truth.position()) / n;
    fine_err += distance(b.pose.position(), truth.position()) / n;
    coarse_yaw += std::fabs(rad_to_deg(wrap_angle(a.pose.yaw - truth.yaw))) / n;
    fine_yaw += std::fabs(rad_to_deg(wrap_angle(b.pose.yaw - truth.yaw))) / n;
  }
  // Measured: 6.7 mm and 0.043 deg on the 0.1 m map, 4.8 mm and 0.025 deg
  // refined on the 0.05 m map.
  EXPECT_LT(fine_err, 0.85 * coarse_err);
  EXPECT_LT(fine_yaw, 0.75 * coarse_yaw);
}

TEST(ScanMatcher, TooFewReturnsLeaveThePredictionStanding) {
  MappedRoom room;
  Scan scan;
  scan.azimuth_rad = {0.0f, 0.1f};
  scan.band_range_m = {2.0f, 2.0f};
  const Pose2 prediction{0.5, 0.5, 0.1};
  ScanMatch m = match_scan(room.mapper.grid(), scan, prediction, ScanMatcherOptions{});
  EXPECT_FALSE(m.ok);
  EXPECT_EQ(m.pose.x, prediction.x);
  EXPECT_EQ(m.returns, 2);
}

}  // namespace
}  // namespace hphs
