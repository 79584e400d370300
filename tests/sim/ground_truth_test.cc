#include "sim/ground_truth.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace hphs {
namespace {

TEST(GroundTruth, RegionIsTheReachableFreeSpaceAndItsWalls) {
  World room = test::square_room(2.0);  // 4 x 4 m inside
  GroundTruth gt(room, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.leaks());
  // Inside 16 m^2 minus the half cell that touches each wall, plus the wall
  // cells bordering it.
  EXPECT_GT(gt.region_area_m2(), 15.0);
  EXPECT_LT(gt.region_area_m2(), 18.5);
  EXPECT_TRUE(gt.in_region({0, 0}));
  EXPECT_FALSE(gt.in_region({30, 0}));  // outside the room
}

TEST(GroundTruth, ObstaclesOutsideTheBandDoNotCount) {
  World room = test::square_room(2.0);
  // An overhead divider and a floor mat: neither crosses the 0.1..0.8 m band.
  room.primitives.push_back(test::box(-2.0, -0.1, 2.0, 0.1, 1.9, 2.2));
  room.primitives.push_back(test::box(-1.0, 1.0, 1.0, 1.5, 0.0, 0.05));
  GroundTruth gt(room, 0.1, 0.1, 0.8);
  EXPECT_FALSE(gt.occupied({0, 0}));
  EXPECT_FALSE(gt.occupied({0, 12}));
  // A band-crossing divider splits the room: half the region.
  World split = test::square_room(2.0);
  split.start = {0.0, -1.0, 0.0};
  split.primitives.push_back(test::box(-2.0, -0.1, 2.0, 0.1, 0.0, 1.0));
  GroundTruth half(split, 0.1, 0.1, 0.8);
  EXPECT_LT(half.region_area_m2(), 0.6 * gt.region_area_m2());
}

TEST(GroundTruth, ThinDiagonalWallDoesNotLeak) {
  World room = test::square_room(3.0);
  Primitive diag;
  diag.type = PrimitiveType::kBox;
  diag.center = {0.0, 0.0};
  diag.size = {9.0, 0.15};  // crosses the room corner to corner, 0.15 m thick
  diag.yaw = kPi / 4;
  diag.z_max = 2.5;
  room.primitives.push_back(diag);
  room.start = {1.5, -1.5, 0.0};
  GroundTruth gt(room, 0.1, 0.1, 0.8);
  EXPECT_TRUE(gt.in_region({15, -15}));    // the start's side
  EXPECT_FALSE(gt.in_region({-15, 15}));   // the other side
  EXPECT_LT(gt.region_area_m2(), 22.0);  // about half of 36 m^2 plus walls
}

TEST(GroundTruth, CompletionCountsKnownRegionCells) {
  World room = test::square_room(1.0);
  GroundTruth gt(room, 0.1, 0.1, 0.8);
  OccupancyGrid map(0.1);
  EXPECT_DOUBLE_EQ(gt.completion(map), 0.0);
  map.ensure_contains({-15, -15}, {15, 15}, 0);
  for (int y = -15; y <= 15; ++y) {
    for (int x = -15; x <= 0; ++x) map.data()[map.index({x, y})] = -2.0f;  // left half known free
  }
  double c = gt.completion(map);
  EXPECT_GT(c, 0.45);
  EXPECT_LT(c, 0.6);
  for (int y = -15; y <= 15; ++y) {
    for (int x = -15; x <= 15; ++x) map.data()[map.index({x, y})] = 2.0f;
  }
  EXPECT_DOUBLE_EQ(gt.completion(map), 1.0);
}

}  // namespace
}  // namespace hphs
