#include "planner/common/look_backlog.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hphs
