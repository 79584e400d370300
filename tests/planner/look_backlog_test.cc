#include "planner/common/look_backlog.h"

#include <gtest/gtest.h>

#include "planner/navigation/navigation.h"
#include "test_util.h"

namespace hphs {
namespace {

// A 3 m wide strip: free on the left, unknown on the right third.
OccupancyGrid strip(int rows_count = 10) {
  std::vector<std::string> rows(rows_count, std::string(20, '.') + std::string(10, '?'));
  return test::grid_from_ascii(rows);
}

TEST(LookBacklog, GivesTheNearestGoalThatStillBordersUnknownAsItsFrontierCell) {
  const OccupancyGrid map = strip();
  LookBacklog looks;
  looks.add({0.5, 0.5});   // deep in known free space: nothing to look at
  looks.add({2.15, 0.55}); // next to the unknown third
  looks.add({2.05, 0.45}); // the same place: merged
  EXPECT_EQ(looks.size(), 2u);
  Vec2 p;
  ASSERT_TRUE(looks.next(map, {0.2, 0.5}, &p));
  // The frontier cell: the last free column (x in [1.9, 2.0)), on the goal's row.
  EXPECT_NEAR(p.x, 1.95, 1e-9);
  EXPECT_NEAR(p.y, 0.55, 1e-9);
  // Taken off, and the goal in the known space never comes.
  EXPECT_FALSE(looks.next(map, {0.2, 0.5}, &p));
  // A goal where one was tried is the same place.
  looks.add({2.1, 0.5});
  EXPECT_FALSE(looks.next(map, {0.2, 0.5}, &p));
}

TEST(LookBacklog, LooksThatMapNothingAreStrikesButLooksWithoutAViewPointAreNot) {
  const OccupancyGrid map = strip(40);
  LookBacklogOptions o;
  o.max_strikes = 2;
  o.min_gain_cells = 50;
  LookBacklog looks(o);
  for (int k = 0; k < 6; ++k) looks.add({2.05, 0.15 + 0.7 * k});
  ASSERT_EQ(looks.size(), 6u);
  Vec2 p;
  ASSERT_TRUE(looks.next(map, {0.2, 0.5}, &p));
  looks.looked(/*reached=*/false, 0);  // no view point: free
  ASSERT_TRUE(looks.next(map, {0.2, 0.5}, &p));
  looks.looked(/*reached=*/true, 10);  // a strike
  ASSERT_TRUE(looks.next(map, {0.2, 0.5}, &p));
  looks.looked(/*reached=*/true, 80);  // mapped something: the strikes start over
  ASSERT_TRUE(looks.next(map, {0.2, 0.5}, &p));
  looks.looked(/*reached=*/true, 0);
  EXPECT_FALSE(looks.exhausted());
  ASSERT_TRUE(looks.next(map, {0.2, 0.5}, &p));
  looks.looked(/*reached=*/true, 0);
  EXPECT_TRUE(looks.exhausted());
  EXPECT_FALSE(looks.next(map, {0.2, 0.5}, &p));
}

TEST(LookBacklog, GoalsBeyondTheDriveWorthALookWait) {
  const OccupancyGrid map = strip();
  LookBacklogOptions o;
  o.max_distance_m = 1.0;
  LookBacklog looks(o);
  looks.add({2.05, 0.5});
  Vec2 p;
  EXPECT_FALSE(looks.next(map, {0.2, 0.5}, &p));  // 1.85 m away
  EXPECT_TRUE(looks.next(map, {1.5, 0.5}, &p));   // 0.55 m away
}

TEST(LookBacklog, CountsKnownCells) {
  EXPECT_EQ(known_cell_count(strip()), 200);
}

// A wall with an opening at its top end splits a 6 x 4 m map; an unknown
// pocket lies just behind the wall, 1.4 m from the robot in a straight line,
// and another on the robot's side, 2.8 m away. Every view point of the
// first is a walk up to the opening away; the second is seen from close
// by. With the costmap the backlog takes the second, whose view point
// navigation reaches first; without, the nearest in a straight line.
TEST(LookBacklog, TakesTheGoalWhoseViewPointIsNearestByPath) {
  std::vector<std::string> rows(40, std::string(60, '.'));
  auto at = [&](int col, int row_from_bottom) -> char& { return rows[39 - row_from_bottom][col]; };
  for (int r = 0; r <= 24; ++r) at(20, r) = '#';
  for (int r = 5; r <= 8; ++r) {
    for (int c = 26; c <= 28; ++c) at(c, r) = '?';
  }
  for (int r = 30; r <= 32; ++r) {
    for (int c = 0; c <= 2; ++c) at(c, r) = '?';
  }
  const OccupancyGrid map = test::grid_from_ascii(rows);
  const Costmap cm = test::bare_costmap(map);
  const Vec2 robot{1.55, 0.65};
  const Vec2 behind_wall{2.95, 0.65}, same_side{0.35, 3.15};
  LookBacklogOptions o;
  o.view_range_m = 9.5;
  o.view_min_from_robot_m = 0.5;
  for (const bool with_costmap : {true, false}) {
    LookBacklog looks(o);
    looks.add(behind_wall);
    looks.add(same_side);
    Vec2 p;
    ASSERT_TRUE(looks.next(map, robot, &p, with_costmap ? &cm : nullptr));
    const Vec2 expected = with_costmap ? same_side : behind_wall;
    EXPECT_LT(distance(p, expected), 0.2) << with_costmap << ": " << p.x << ", " << p.y;
  }
}

// A look's line of sight: through the free cells of an opening, yes; through
// an unknown cell of a wall (a hole where the wall was mapped at a grazing
// angle), no.
TEST(LookBacklog, AViewLineCrossesAnOpeningButNotAHoleInAWall) {
  // Row 0 at the top; cells of 0.1 m. A wall at column 5 with a free gap
  // (rows 1-2) and an unknown hole (row 5); unknown beyond column 9.
  const OccupancyGrid map = test::grid_from_ascii({".....#....??",
                                                   "..........??",
                                                   "..........??",
                                                   ".....#....??",
                                                   ".....#....??",
                                                   ".....?....??",
                                                   ".....#....??"});
  auto cell = [&](int col, int row) { return map.cell_of({col * 0.1 + 0.05, (6 - row) * 0.1 + 0.05}); };
  EXPECT_TRUE(view_reveals(map, cell(1, 1), cell(9, 1), 9.5));   // through the gap
  EXPECT_FALSE(view_reveals(map, cell(1, 5), cell(9, 5), 9.5));  // through the hole
  EXPECT_FALSE(view_reveals(map, cell(1, 4), cell(9, 4), 9.5));  // through the wall
  EXPECT_FALSE(view_reveals(map, cell(1, 1), cell(9, 1), 0.5));  // out of range
}

}  // namespace
}  // namespace hphs
