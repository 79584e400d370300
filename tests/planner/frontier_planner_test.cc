#include "planner/frontier/frontier_planner.h"

#include <gtest/gtest.h>

#include "planner/navigation/costmap.h"
#include "test_util.h"

namespace hphs {
namespace {

std::vector<uint8_t> detect(const OccupancyGrid& g) {
  std::vector<uint8_t> flags(static_cast<size_t>(g.width()) * g.height(), 0);
  detect_frontier_cells(g, {0, 0}, {g.width() - 1, g.height() - 1}, FrontierOptions{}, &flags);
  return flags;
}

TEST(FrontierDetection, UnknownCellsOnTheFreeBoundaryAreFrontier) {
  OccupancyGrid g = test::grid_from_ascii({
      "??????????",
      "??????????",
      "..........",
      "..........",
      "#########.",
  });
  std::vector<uint8_t> f = detect(g);
  // Row 3 from the bottom (y = 3) is the first unknown row: frontier where
  // it has 3 unknown and 3 free neighbours (not the grid's edge columns).
  for (int x = 1; x < 9; ++x) EXPECT_TRUE(f[g.index({x, 3})]) << x;
  EXPECT_FALSE(f[g.index({5, 4})]);  // deep unknown: no free neighbour
  EXPECT_FALSE(f[g.index({5, 2})]);  // free cells are never frontier
}

TEST(FrontierDetection, UnknownNextToOnlyObstaclesIsNotFrontier) {
  OccupancyGrid g = test::grid_from_ascii({
      "??????",
      "######",
      "......",
      "......",
  });
  std::vector<uint8_t> f = detect(g);
  for (int x = 0; x < 6; ++x) EXPECT_FALSE(f[g.index({x, 3})]);
}

TEST(FrontierPlanner, GoesToTheGroupNearestByPathNotByStraightLine) {
  // Robot in the left room. The right frontier is 2.5 m away in a straight
  // line but behind a wall; the bottom-left one is 3 m away by path.
  std::vector<std::string> rows = {
      "........................#.....??????",
      "........................#.....??????",
      "........................#.....??????",
      "........................#.....??????",
      "........................#...........",
      "........................#...........",
      "........................#...........",
      "........................#...........",
      "........................#...........",
      "...........................#........",
      "...........................#........",
      "...........................#........",
      "..........??????????.......#........",
      "..........??????????.......#........",
  };
  OccupancyGrid g = test::grid_from_ascii(rows);
  Costmap cm = test::bare_costmap(g);
  FrontierPlanner p{FrontierOptions{}};
  PlannerDecision d = p.plan(test::whole_map_input(g, cm, {2.2, 0.9, 0.0}));
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_LT(d.goal.x, 2.1);  // the bottom-left group
  EXPECT_LT(d.goal.y, 0.3);
}

TEST(FrontierRules, ASolidBlocksOutlineYieldsNoFrontier) {
  // A 12 m x 6 m hall; a 2 m block whose inside was never seen, its outline
  // mapped with 3-cell holes (grazing views) on the left and the top, so
  // the unknown inside borders free cells there. Unknown also lies beyond
  // x = 11 m: a true frontier, farther than the rule's view range.
  std::vector<std::string> rows(60, std::string(120, '.'));
  auto set = [&](int x, int y, char c) { rows[59 - y][x] = c; };
  for (int y = 20; y < 40; ++y) {
    for (int x = 30; x < 50; ++x) {
      bool edge = x == 30 || x == 49 || y == 20 || y == 39;
      set(x, y, edge ? '#' : '?');
    }
    for (int x = 110; x < 120; ++x) set(x, y, '?');
  }
  for (int k = 29; k <= 31; ++k) set(30, k, '.');
  for (int k = 39; k <= 41; ++k) set(k, 39, '.');
  OccupancyGrid g = test::grid_from_ascii(rows);
  const std::vector<uint8_t> dense = detect(g);
  auto count_in = [&](const std::vector<uint8_t>& f, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < g.height(); ++y) {
      for (int x = x0; x < x1; ++x) n += f[y * g.width() + x] != 0;
    }
    return n;
  };
  ASSERT_GT(count_in(dense, 30, 50), 0) << "the dense predicate flags the block's holes";
  ASSERT_GT(count_in(dense, 100, 120), 0);
  Costmap cm = test::bare_costmap(g);
  FrontierPlanner p{FrontierOptions{}};
  const Pose2 views[] = {{1.5, 3.0, 0}, {1.8, 2.5, 0}, {1.8, 3.5, 0}, {1.2, 2.2, 0}, {1.2, 3.8, 0},
                         {4.0, 5.5, 0}, {3.5, 5.4, 0}, {4.5, 5.4, 0}, {4.0, 5.0, 0}, {3.2, 5.0, 0}};
  double t = 0.0;
  for (const Pose2& v : views) {
    PlannerInput in = test::whole_map_input(g, cm, v);
    in.time_s = t += 0.1;
    p.plan(in);
  }
  // The frontier cells the planner kept, phantoms removed: what it draws.
  std::vector<uint8_t> live(dense.size(), 0);
  for (const Vec2& f : p.debug().frontiers) live[g.index(g.cell_of(f))] = 1;
  EXPECT_EQ(count_in(live, 30, 50), 0) << "the block's inside is a phantom";
  EXPECT_EQ(count_in(live, 100, 120), count_in(dense, 100, 120)) << "the far frontier stays";
}

TEST(FrontierPlanner, DoneWhenNoFrontierIsLeftAndBlacklistsUnreachableGoals) {
  OccupancyGrid closed = test::grid_from_ascii({
      "##########",
      "#........#",
      "#........#",
      "##########",
  });
  Costmap cm = test::bare_costmap(closed);
  FrontierOptions o;
  FrontierPlanner p{o};
  // Done once the empty frontier has been confirmed for done_confirm_cycles.
  for (int k = 1; k < o.done_confirm_cycles; ++k) {
    EXPECT_EQ(p.plan(test::whole_map_input(closed, cm, {0.45, 0.15, 0})).kind, PlannerDecision::Kind::kKeep);
  }
  EXPECT_EQ(p.plan(test::whole_map_input(closed, cm, {0.45, 0.15, 0})).kind, PlannerDecision::Kind::kDone);

  OccupancyGrid open = test::grid_from_ascii({
      "??????????",
      "??????????",
      "..........",
      "..........",
  });
  Costmap cm2 = test::bare_costmap(open);
  FrontierPlanner q{FrontierOptions{}};
  PlannerInput in = test::whole_map_input(open, cm2, {0.45, 0.05, 0});
  PlannerDecision d = q.plan(in);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  // Navigation reports it unreachable: the group around it is dropped and,
  // with the whole 1 m frontier within the blacklist radius, nothing is left.
  in.events = {{NavEvent::Kind::kUnreachable, d.goal, d.goal_id}};
  PlannerDecision e = q.plan(in);
  in.events.clear();
  for (int k = 1; k < o.done_confirm_cycles && e.kind == PlannerDecision::Kind::kKeep; ++k) e = q.plan(in);
  if (e.kind == PlannerDecision::Kind::kGoal) {
    EXPECT_GT(distance(e.goal, d.goal), 0.99);
  } else {
    EXPECT_EQ(e.kind, PlannerDecision::Kind::kDone);
  }
}

// The far side of a door as a 3.5 m sensor maps it (test::door_patch(146)): its
// dense cells fall into groups under min_group_cells, and the baseline
// declared a TurtleBot3 Burger's generated rooms world 146 done at 22.6 %.
// Its open edge cells, one group, keep the exploration going.
TEST(FrontierPlanner, ADoorsFarSideSeenAtTheRangeCapIsNotTheEnd) {
  const OccupancyGrid g = test::grid_from_ascii(test::door_patch(146));
  const Costmap cm = test::costmap(g, 0.15, 0.3);
  auto verdict = [&](int open_edge_min_cells) {
    FrontierOptions o;
    o.open_edge_min_cells = open_edge_min_cells;
    FrontierPlanner p{o};
    return test::decide(&p, g, cm, {2.75, 1.5, kPi / 2}, o.done_confirm_cycles + 1);
  };
  const PlannerDecision d = verdict(10);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GT(d.goal.y, 3.1);  // past the door
  EXPECT_EQ(verdict(0).kind, PlannerDecision::Kind::kDone);
}

// A room seen through a window the robot cannot pass: its frontier has no
// path, so the planner looks at it from a view point. A look that mapped a
// wedge (look_min_gain_cells or more) leaves the place open for the next
// look, taken from elsewhere; one that mapped less blacklists it, as a goal
// reached while still a frontier always was.
TEST(FrontierPlanner, ALookThatMappedAWedgeKeepsItsPlaceOpen) {
  auto room = [](int known_from_col) {
    std::vector<std::string> rows(12, std::string(30, '?'));
    for (int r = 0; r < 12; ++r) {
      for (int c = 0; c <= 8; ++c) rows[r][c] = (r == 0 || r == 11 || c == 0 || c == 5) ? '#' : '.';
      for (int c = known_from_col; c < 30; ++c) rows[r][c] = '.';
    }
    return test::grid_from_ascii(rows);
  };
  const OccupancyGrid before = room(30);
  const Costmap cm = test::bare_costmap(before);
  for (const int gain_cols : {6, 3}) {  // 72 cells mapped elsewhere by the look, then 36
    FrontierPlanner p{FrontierOptions{}};
    const Pose2 robot{0.25, 0.35, 0.0};
    PlannerDecision d = p.plan(test::whole_map_input(before, cm, robot));
    ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
    ASSERT_TRUE(d.look);
    EXPECT_GT(d.goal.x, 0.8);  // beyond the wall
    const OccupancyGrid after = room(30 - gain_cols);
    const Costmap cm2 = test::bare_costmap(after);
    PlannerInput in = test::whole_map_input(after, cm2, robot);
    in.events = {{NavEvent::Kind::kReached, d.goal, d.goal_id}};
    PlannerDecision e = p.plan(in);
    in.events.clear();
    for (int k = 0; k < 20 && e.kind == PlannerDecision::Kind::kKeep; ++k) e = p.plan(in);
    if (gain_cols == 6) {
      ASSERT_EQ(e.kind, PlannerDecision::Kind::kGoal);
      EXPECT_LT(distance(e.goal, d.goal), 1.0) << "the place stays open after a look that mapped 72 cells";
    } else if (e.kind == PlannerDecision::Kind::kGoal) {
      EXPECT_GE(distance(e.goal, d.goal), 1.0) << "a look that mapped 36 cells blacklists its place";
    }
  }
}

}  // namespace
}  // namespace hphs
