#include "sim/truth/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/truth/generate.h"
#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/physics.h"
#include "sim/truth/world.h"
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

CellIndex at(double x, double y) {
  return {static_cast<int>(std::floor(x / 0.1)), static_cast<int>(std::floor(y / 0.1))};
}

GroundTruthOptions robot_options() {
  GroundTruthOptions o;
  o.robot_radius_m = 0.3;  // 0.6 m wide
  o.body_lo_m = 0.1;
  o.body_hi_m = 1.2;       // taller than the window's lintel
  o.mapping_range_m = 10.0;
  return o;
}

// An 8 x 8 m room. Wall A (y = 0.9 .. 1.1) has a 0.5 m gap: the robot
// cannot pass it, the LiDAR sees through. Wall B (x = 1.9 .. 2.1, below A)
// has a 0.4 m window at band height under a lintel at 0.9 .. 2.5 m: the band
// is open, the robot's 1.2 m body is not.
World gap_and_window_room() {
  World w = test::square_room(4.0);
  w.start = {-2.0, -2.0, 0.0};
  w.primitives.push_back(test::box(-4.0, 0.9, -0.25, 1.1));
  w.primitives.push_back(test::box(0.25, 0.9, 4.0, 1.1));
  w.primitives.push_back(test::box(1.9, -4.0, 2.1, -2.2));
  w.primitives.push_back(test::box(1.9, -1.8, 2.1, 0.9));
  w.primitives.push_back(test::box(1.9, -2.2, 2.1, -1.8, 0.9, 2.5));  // the lintel
  return w;
}

TEST(GroundTruth, ObservableIsWhatTheRobotCanSeeFromWhereItFits) {
  World w = gap_and_window_room();
  GroundTruth gt(w, robot_options());
  // Reachable: the start's room only.
  EXPECT_TRUE(gt.reachable(at(-2.0, -2.0)));
  EXPECT_TRUE(gt.reachable(at(1.0, -2.0)));
  EXPECT_FALSE(gt.reachable(at(0.0, 1.0)));   // in the gap
  EXPECT_FALSE(gt.reachable(at(0.0, 3.0)));   // behind it
  EXPECT_FALSE(gt.reachable(at(3.0, -2.0)));  // behind the window
  // Seen through the gap and through the window.
  EXPECT_TRUE(gt.in_region(at(0.0, 3.0)));
  EXPECT_TRUE(gt.in_region(at(0.05, 3.95)));  // the far wall's inner face row
  EXPECT_TRUE(gt.in_region(at(3.0, -2.0)));
  // Free, connected to the start, but never in line of sight.
  EXPECT_TRUE(gt.in_free_region(at(3.5, 1.5)));
  EXPECT_FALSE(gt.in_region(at(3.5, 1.5)));
  EXPECT_TRUE(gt.in_free_region(at(2.3, 0.5)));
  EXPECT_FALSE(gt.in_region(at(2.3, 0.5)));
  // The reachable room and its walls are all observable.
  for (const CellIndex& c : gt.free_region()) {
    if (gt.reachable(c)) {
      EXPECT_TRUE(gt.in_region(c)) << c.x << "," << c.y;
    }
  }
  CellIndex wall = at(-2.0, -2.0);
  while (!gt.occupied(wall)) --wall.x;
  EXPECT_TRUE(gt.in_region(wall));  // a wall cell bounding it
  EXPECT_LT(gt.region_area_m2(), gt.free_area_m2() - 5.0);
  EXPECT_GT(gt.region_area_m2(), 0.4 * 64.0);
  // A map that knows the whole observable region is complete; the old ratio is not.
  OccupancyGrid map(0.1);
  map.ensure_contains(gt.lo(), {gt.lo().x + gt.width() - 1, gt.lo().y + gt.height() - 1}, 0);
  for (const CellIndex& c : gt.region()) map.data()[map.index(c)] = -2.0f;
  EXPECT_DOUBLE_EQ(gt.completion(map), 1.0);
  EXPECT_LT(gt.completion_free(map), 0.95);
}

TEST(GroundTruth, ARangeLimitsWhatIsObservable) {
  World w = test::square_room(8.0);  // 16 x 16 m, start in the middle
  w.primitives.push_back(test::box(-7.0, -0.5, 7.0, 0.5));  // a 14 m block...
  w.primitives.push_back(test::box(-0.5, -7.0, 0.5, 7.0));  // ...crossed: four bays around the start
  w.start = {-4.0, -4.0, 0.0};
  GroundTruthOptions o = robot_options();
  o.mapping_range_m = 3.0;
  GroundTruth gt(w, o);
  // Everything is reachable around the cross; a 3 m range still sees it all.
  EXPECT_TRUE(gt.reachable(at(4.0, 4.0)));
  EXPECT_TRUE(gt.in_region(at(4.0, 4.0)));
  EXPECT_NEAR(gt.region_area_m2(), gt.free_area_m2(), 0.02 * gt.free_area_m2());
}

TEST(GroundTruth, AWedgedStartReachesNothingAndTheOpenSceneSaysWhere) {
  World w = test::square_room(2.0);
  // The start in a 0.4 m slot between two blocks: the 0.6 m robot fits nowhere.
  w.primitives.push_back(test::box(-2.0, -2.0, -0.2, 2.0));
  w.primitives.push_back(test::box(0.2, -2.0, 2.0, 2.0));
  GroundTruth gt(w, robot_options());
  EXPECT_EQ(gt.reachable_cells(), 0);
  EXPECT_FALSE(gt.leaks());

  World open;
  open.name = "open";
  open.primitives = {test::box(2.0, -1.0, 2.2, 1.0)};
  GroundTruth o(open, robot_options());
  EXPECT_TRUE(o.leaks());
  EXPECT_GT(std::abs(o.leak_point().x) + std::abs(o.leak_point().y), 0.5);
}

}  // namespace
}  // namespace hphs

namespace hphs {
namespace {

// The incremental count equals a recount after every insert, through map
// growth, on a paper scene.
TEST(KnownCount, EqualsTheRecountAfterEveryInsert) {
  World world = load_world("worlds/maze.yaml");
  GroundTruthOptions o;
  o.robot_radius_m = 0.35;
  GroundTruth truth(world, o);
  Physics physics(world, RobotOptions{}, 0.02);
  Lidar lidar(LidarOptions{}, 3);
  Mapper mapper(MapperOptions{});
  KnownCount count(truth);
  Scan scan;
  int checked = 0;
  for (int k = 0; k < 40; ++k) {
    // Poses on a spiral around the start, turning, some inside obstacles'
    // shadows: the map grows and cells change class both ways.
    const double a = 0.4 * k, r = 0.1 * k;
    const Pose2 pose{world.start.x + r * std::cos(a), world.start.y + r * std::sin(a), a};
    lidar.scan(physics, pose, &scan);
    mapper.insert(scan);
    count.apply(mapper.last_changes());
    ASSERT_EQ(count.region_cells(), truth.known_cells(mapper.grid())) << k;
    ASSERT_EQ(count.free_region_cells(), truth.known_free_cells(mapper.grid())) << k;
    checked += count.region_cells() > 0;
  }
  EXPECT_GT(checked, 30);
}

// The sweep's definition, ray by ray: from every reachable cell on the
// 0.3 m lattice (and the start's cell), 360 rays walked cell by cell up to
// the range, each stopping at the first occupied cell (observable) or at
// the raster's edge; occupied cells next to an observable free one join.
// The sweep replays its rays as a tree, 64 viewpoints at a time; it must
// find exactly this region, cell for cell.
TEST(GroundTruth, TheObservableRegionIsWhatRaysFromTheLatticeSeeOneByOne) {
  for (const char* kind : {"hazards", "maze", "rooms"}) {
    GenerateOptions g;
    g.kind = kind;
    g.seed = 11;
    g.width_m = 24.0;
    g.height_m = 17.0;
    World w = generate_world(g);
    GroundTruthOptions o;
    o.robot_radius_m = 0.3;
    o.mapping_range_m = 6.0;
    GroundTruth gt(w, o);
    const int W = gt.width(), H = gt.height();
    auto occ = [&](int x, int y) { return gt.occupied({gt.lo().x + x, gt.lo().y + y}); };
    std::vector<uint8_t> seen(static_cast<size_t>(W) * H, 0);
    const CellIndex start{static_cast<int>(std::floor(w.start.x / 0.1)) - gt.lo().x,
                          static_cast<int>(std::floor(w.start.y / 0.1)) - gt.lo().y};
    const double range = o.mapping_range_m / 0.1;
    for (int vy = 0; vy < H; ++vy) {
      for (int vx = 0; vx < W; ++vx) {
        const bool lattice = vx % 3 == 0 && vy % 3 == 0;
        if (!gt.reachable({gt.lo().x + vx, gt.lo().y + vy}) || !(lattice || CellIndex{vx, vy} == start)) continue;
        seen[vy * W + vx] = 1;
        for (int k = 0; k < 360; ++k) {
          const double dx = std::cos(2.0 * M_PI * (k + 0.5) / 360), dy = std::sin(2.0 * M_PI * (k + 0.5) / 360);
          int x = vx, y = vy;
          const double tdx = std::abs(1.0 / dx), tdy = std::abs(1.0 / dy);
          double tx = 0.5 * tdx, ty = 0.5 * tdy;
          for (;;) {
            double t;
            if (tx < ty) {
              t = tx;
              tx += tdx;
              x += dx > 0 ? 1 : -1;
            } else {
              t = ty;
              ty += tdy;
              y += dy > 0 ? 1 : -1;
            }
            if (t > range || x < 0 || y < 0 || x >= W || y >= H) break;
            seen[y * W + x] = 1;
            if (occ(x, y)) break;
          }
        }
      }
    }
    int mismatches = 0, in_region = 0;
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        bool in = seen[y * W + x] != 0;
        for (int ddy = -1; ddy <= 1 && !in && occ(x, y); ++ddy) {
          for (int ddx = -1; ddx <= 1 && !in; ++ddx) {
            const int xx = x + ddx, yy = y + ddy;
            in = xx >= 0 && yy >= 0 && xx < W && yy < H && seen[yy * W + xx] && !occ(xx, yy);
          }
        }
        in_region += in;
        if (in != gt.in_region({gt.lo().x + x, gt.lo().y + y})) ++mismatches;
      }
    }
    EXPECT_GT(in_region, 10000) << kind;
    EXPECT_EQ(mismatches, 0) << kind;
  }
}

}  // namespace
}  // namespace hphs
