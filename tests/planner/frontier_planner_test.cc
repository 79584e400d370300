#include "planner/frontier_planner.h"

#include <gtest/gtest.h>

#include "planner/costmap.h"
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

PlannerInput input_for(const OccupancyGrid& g, const Costmap& cm, Pose2 pose) {
  PlannerInput in;
  in.map = &g;
  in.costmap = &cm;
  in.pose = pose;
  in.dirty_lo = {0, 0};
  in.dirty_hi = {g.width() - 1, g.height() - 1};
  return in;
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
  PlannerDecision d = p.plan(input_for(g, cm, {2.2, 0.9, 0.0}));
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_LT(d.goal.x, 2.1);  // the bottom-left group
  EXPECT_LT(d.goal.y, 0.3);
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
    EXPECT_EQ(p.plan(input_for(closed, cm, {0.45, 0.15, 0})).kind, PlannerDecision::Kind::kKeep);
  }
  EXPECT_EQ(p.plan(input_for(closed, cm, {0.45, 0.15, 0})).kind, PlannerDecision::Kind::kDone);

  OccupancyGrid open = test::grid_from_ascii({
      "??????????",
      "??????????",
      "..........",
      "..........",
  });
  Costmap cm2 = test::bare_costmap(open);
  FrontierPlanner q{FrontierOptions{}};
  PlannerInput in = input_for(open, cm2, {0.45, 0.05, 0});
  PlannerDecision d = q.plan(in);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  // Navigation reports it unreachable: the group around it is dropped and,
  // with the whole 1 m frontier within the blacklist radius, nothing is left.
  in.events = {{NavEvent::Kind::kUnreachable, d.goal}};
  PlannerDecision e = q.plan(in);
  in.events.clear();
  for (int k = 1; k < o.done_confirm_cycles && e.kind == PlannerDecision::Kind::kKeep; ++k) e = q.plan(in);
  if (e.kind == PlannerDecision::Kind::kGoal) {
    EXPECT_GT(distance(e.goal, d.goal), 0.99);
  } else {
    EXPECT_EQ(e.kind, PlannerDecision::Kind::kDone);
  }
}

}  // namespace
}  // namespace hphs
