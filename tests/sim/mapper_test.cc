#include "sim/mapping/mapper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/truth/lidar.h"
#include "sim/truth/physics.h"
#include "test_util.h"

namespace hphs {
namespace {

// A hand-made scan: `columns` evenly spaced azimuths, band ranges given.
Scan synthetic_scan(Pose2 pose, const std::vector<float>& band) {
  Scan s;
  s.pose = pose;
  const int n = static_cast<int>(band.size());
  for (int k = 0; k < n; ++k) s.azimuth_rad.push_back(static_cast<float>(-kPi + 2.0 * kPi * k / n));
  s.elevation_rad = {0.0f};
  s.range_m = band;
  s.band_range_m = band;
  return s;
}

TEST(Mapper, ReturnIsOccupiedAndTheRayBeforeItFree) {
  MapperOptions o;
  Mapper m(o);
  // Four columns: -180, -90, 0, +90 deg. A wall 2 m ahead, nothing elsewhere.
  Scan s = synthetic_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, 2.02f, Scan::kNoReturn});
  for (int i = 0; i < 3; ++i) m.insert(s);
  const OccupancyGrid& g = m.grid();
  // The hit lands half a cell behind the surface: x = 0.05 + 2.02 + 0.05.
  EXPECT_EQ(g.state(g.cell_of({2.12, 0.05})), CellState::kOccupied);
  for (double x = 0.2; x < 1.8; x += 0.1) {
    EXPECT_EQ(g.state(g.cell_of({x, 0.05})), CellState::kFree) << x;
  }
  // Beyond the wall: unknown.
  EXPECT_EQ(g.state(g.cell_of({2.6, 0.05})), CellState::kUnknown);
  // A column without a return is traced free up to the 10 m mapping range.
  EXPECT_EQ(g.state(g.cell_of({0.05, 9.5})), CellState::kFree);
  EXPECT_EQ(g.state(g.cell_of({0.05, 10.6})), CellState::kUnknown);
  // Off the rays: unknown.
  EXPECT_EQ(g.state(g.cell_of({3.0, 3.0})), CellState::kUnknown);
}

TEST(Mapper, OneMissDoesNotClearAWallButRepeatedMissesDo) {
  MapperOptions o;
  Mapper m(o);
  Scan wall = synthetic_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, 2.02f, Scan::kNoReturn});
  m.insert(wall);
  CellIndex c = m.grid().cell_of({2.12, 0.05});
  ASSERT_EQ(m.grid().state(c), CellState::kOccupied);
  Scan open = synthetic_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, 5.0f, Scan::kNoReturn});
  m.insert(open);
  EXPECT_NE(m.grid().state(c), CellState::kFree);
  for (int i = 0; i < 5; ++i) m.insert(open);
  EXPECT_EQ(m.grid().state(c), CellState::kFree);
}

// The same columns from a two-channel 3-D LiDAR at 0.75 m: a level beam
// (the band's return, as given) and one 0.2 rad down that meets the floor
// within range (or the same surface first). kDropped: neither returned.
constexpr float kDropped = -2.0f;
Scan synthetic_3d_scan(Pose2 pose, const std::vector<float>& band) {
  Scan s = synthetic_scan(pose, band);
  const float down = -0.2f;
  s.elevation_rad = {0.0f, down};
  const int n = s.columns();
  const float floor_range = static_cast<float>(s.mount_height_m / std::sin(-down));
  s.range_m.assign(2 * n, Scan::kNoReturn);
  for (int k = 0; k < n; ++k) {
    if (band[k] == kDropped) {
      s.band_range_m[k] = Scan::kNoReturn;
      continue;
    }
    s.range_m[k] = band[k];
    s.range_m[n + k] = band[k] == Scan::kNoReturn ? floor_range : std::min(floor_range, band[k] / std::cos(down));
  }
  return s;
}

// A column whose returns were all dropped (glass, a black surface, a
// sensor fault) is traced free to the mapping range, but not through a wall
// the map already holds: the far side stays unknown, and the wall stays.
// A 2-D LiDAR's empty column is open space and is traced free as before.
TEST(Mapper, ADroppedColumnDoesNotClearPastAMappedWall) {
  Mapper m{MapperOptions{}};
  m.insert(synthetic_3d_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, 2.02f, Scan::kNoReturn}));
  const CellIndex wall = m.grid().cell_of({2.12, 0.05});
  ASSERT_EQ(m.grid().state(wall), CellState::kOccupied);
  const Scan dropped = synthetic_3d_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, kDropped, Scan::kNoReturn});
  for (int i = 0; i < 10; ++i) m.insert(dropped);
  EXPECT_EQ(m.grid().state(wall), CellState::kOccupied);
  for (double x = 2.3; x < 9.9; x += 0.1) {
    EXPECT_EQ(m.grid().state(m.grid().cell_of({x, 0.05})), CellState::kUnknown) << x;
  }
  EXPECT_EQ(m.grid().state(m.grid().cell_of({1.0, 0.05})), CellState::kFree);
  // The columns that met no wall are still free to the range.
  EXPECT_EQ(m.grid().state(m.grid().cell_of({0.05, 9.5})), CellState::kFree);

  Mapper planar{MapperOptions{}};
  planar.insert(synthetic_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, 2.02f, Scan::kNoReturn}));
  const Scan open = synthetic_scan({0.05, 0.05, 0.0}, {Scan::kNoReturn, Scan::kNoReturn, Scan::kNoReturn, Scan::kNoReturn});
  for (int i = 0; i < 3; ++i) planar.insert(open);
  EXPECT_EQ(planar.grid().state(planar.grid().cell_of({5.0, 0.05})), CellState::kFree);
}

// Every cell the mapper marks keeps unknown cells around it inside the
// window, so a frontier is never cut off by the window's edge. A robot
// driving along x with nothing in sight: each scan is traced free to the
// mapping range, and one of these scans ends in the window's last column
// unless the window keeps a margin (a Waffle Pi declared its start room
// done at 16.9 % this way, the door's frontier outside the window).
TEST(Mapper, TheWindowKeepsUnknownCellsAroundEverythingItMarks) {
  Mapper m{MapperOptions{}};
  const std::vector<float> open(36, Scan::kNoReturn);
  for (double x = 0.0; x < 30.0; x += 0.05) {
    for (int i = 0; i < 3; ++i) m.insert(synthetic_scan({x, 0.05, 0.0}, open));
    CellIndex lo, hi;
    ASSERT_TRUE(m.grid().known_bounds(&lo, &hi));
    const OccupancyGrid& g = m.grid();
    EXPECT_GE(lo.x - g.origin_x(), 2) << "x = " << x;
    EXPECT_GE(lo.y - g.origin_y(), 2) << "x = " << x;
    EXPECT_GE(g.origin_x() + g.width() - 1 - hi.x, 2) << "x = " << x;
    EXPECT_GE(g.origin_y() + g.height() - 1 - hi.y, 2) << "x = " << x;
    if (HasFailure()) break;
  }
}

// A LiDAR that cannot see its first 0.4 m (a VLP-16 on a Jackal) beside a
// wall 0.38 to 0.45 m away: with range noise, some of its level beams read
// nearer than the minimum and return nothing, or every beam of a column
// does. None of them may clear the cells behind the wall: the beam ended
// at the wall its neighbours saw (or that the map holds). Traced on to the
// mapping range, such beams made free space outside the world, and every
// planner chased frontiers there.
TEST(Mapper, BeamsLostBesideAWallDoNotClearBehindIt) {
  for (double gap : {0.38, 0.41, 0.45}) {
    World w;
    w.name = "wall";
    w.start = {0.0, 0.0, 0.0};
    w.primitives = {test::box(-5.0, -gap - 0.15, 5.0, -gap)};
    Physics physics(w, RobotOptions{}, 0.02);
    LidarOptions lo;
    lo.mount_height_m = 0.4;
    lo.columns = 1800;
    lo.min_range_m = 0.4;
    lo.noise_sigma_m = 0.015;
    Lidar lidar(lo, 7);
    Mapper m(MapperOptions{});
    Scan s;
    // Seen first from 2 m away, then driven along at `gap`.
    lidar.scan(physics, {0.0, 1.6, 0.0}, &s);
    m.insert(s);
    int lost = 0;
    for (double x = -2.0; x <= 2.0; x += 0.05) {
      lidar.scan(physics, {x, 0.0, 0.0}, &s);
      for (float r : s.range_m) lost += r == Scan::kNoReturn;
      m.insert(s);
    }
    ASSERT_GT(lost, 0) << "gap " << gap;
    int behind = 0;
    for (double x = -3.0; x <= 3.0; x += 0.1) {
      for (double y = -gap - 0.4; y > -gap - 3.0; y -= 0.1) {
        behind += m.grid().state(m.grid().cell_of({x, y})) == CellState::kFree;
      }
    }
    EXPECT_EQ(behind, 0) << "gap " << gap;
    EXPECT_EQ(m.grid().state(m.grid().cell_of({0.0, 0.5})), CellState::kFree) << "gap " << gap;
  }
}

TEST(Mapper, GridGrowsWithTheRobotAndKeepsWhatItKnew) {
  MapperOptions o;
  Mapper m(o);
  std::vector<float> ring(36, 3.0f);
  for (int i = 0; i < 2; ++i) m.insert(synthetic_scan({0, 0, 0}, ring));
  CellIndex near = m.grid().cell_of({1.0, 0.05});
  ASSERT_EQ(m.grid().state(near), CellState::kFree);
  int w0 = m.grid().width();
  for (int i = 0; i < 2; ++i) m.insert(synthetic_scan({40, 0, 0}, ring));
  EXPECT_GT(m.grid().width(), w0);
  EXPECT_EQ(m.grid().state(near), CellState::kFree);
  EXPECT_EQ(m.grid().state(m.grid().cell_of({41.0, 0.05})), CellState::kFree);
  EXPECT_EQ(m.grid().state(m.grid().cell_of({20.0, 0.05})), CellState::kUnknown);
}

// A 0.2 m cart 3 m ahead, a wall 6 m ahead; the robot drives at it
// head-on and stops 0.45 m short. Seen by the low beams from afar, the cart
// is overflown by every beam once the robot is within about 2 m, and the
// band's nearest return is then the wall behind it: the cart must stay.
TEST(Mapper, ALowCartApproachedHeadOnIsNeverCleared) {
  World w;
  w.name = "cart";
  w.start = {-5.0, 0.0, 0.0};
  w.primitives = {test::box(2.8, -0.3, 3.4, 0.3, 0.0, 0.2), test::box(6.0, -5.0, 6.2, 5.0)};
  Physics physics(w, RobotOptions{}, 0.02);
  LidarOptions lo;
  lo.noise_sigma_m = 0.0;
  Lidar lidar(lo, 1);
  Mapper m(MapperOptions{});
  Scan s;
  const CellIndex front = m.grid().cell_of({2.85, 0.05});
  bool seen = false;
  for (double x = -1.0; x <= 2.35; x += 0.05) {
    lidar.scan(physics, {x, 0.0, 0.0}, &s);
    m.insert(s);
    seen = seen || m.grid().state(front) == CellState::kOccupied;
    if (seen) {
      EXPECT_EQ(m.grid().state(front), CellState::kOccupied) << "robot at x = " << x;
    }
  }
  EXPECT_TRUE(seen);
  // The band return the old mapper traced through: the wall behind.
  int k = s.columns() / 2;
  EXPECT_GT(s.band_range_m[k], 3.0f);
  // The floor between robot and cart, and the space above the cart up to
  // the wall, are still mapped as usual.
  EXPECT_EQ(m.grid().state(m.grid().cell_of({2.6, 0.05})), CellState::kFree);
  EXPECT_EQ(m.grid().state(m.grid().cell_of({5.0, 0.05})), CellState::kFree);
  EXPECT_EQ(m.grid().state(m.grid().cell_of({6.05, 0.05})), CellState::kOccupied);
}

// A shelf above the band (0.9 .. 2 m) is not an obstacle of the 2-D map:
// the beams under it clear its footprint.
TEST(Mapper, BeamsUnderAnOverheadShelfClearItsFootprint) {
  World w;
  w.name = "shelf";
  w.start = {-5.0, 0.0, 0.0};
  w.primitives = {test::box(2.0, -0.5, 3.0, 0.5, 0.9, 2.0), test::box(6.0, -5.0, 6.2, 5.0)};
  Physics physics(w, RobotOptions{}, 0.02);
  LidarOptions lo;
  lo.noise_sigma_m = 0.0;
  Lidar lidar(lo, 1);
  Mapper m(MapperOptions{});
  Scan s;
  for (int i = 0; i < 3; ++i) {
    lidar.scan(physics, {0.0, 0.0, 0.0}, &s);
    m.insert(s);
  }
  EXPECT_EQ(m.grid().state(m.grid().cell_of({2.5, 0.05})), CellState::kFree);
}

}  // namespace
}  // namespace hphs
