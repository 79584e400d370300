#include "planner/navigation/grid_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/navigation/navigation.h"
#include "test_util.h"

namespace hphs {
namespace {

using test::bare_costmap;

double path_length(const std::vector<CellIndex>& p) {
  double len = 0;
  for (size_t i = 1; i < p.size(); ++i) len += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return len;
}

TEST(GridSearch, AStarGoesAroundAWall) {
  OccupancyGrid g = test::grid_from_ascii({
      "..........",
      "....#.....",
      "....#.....",
      "....#.....",
      "....#.....",
  });
  Costmap cm = bare_costmap(g);
  GridSearch s;
  std::vector<CellIndex> path;
  ASSERT_TRUE(s.astar(cm, {1, 1}, {8, 1}, &path));
  EXPECT_EQ(path.front(), (CellIndex{1, 1}));
  EXPECT_EQ(path.back(), (CellIndex{8, 1}));
  for (const CellIndex& c : path) EXPECT_NE(g.state(c), CellState::kOccupied);
  // Over the wall's top at (4, 4) and down again: the octile optimum is
  // 3 diagonals up, 3 diagonals down and one straight step.
  bool over = false;
  for (const CellIndex& c : path) over |= (c.x == 4 && c.y == 4);
  EXPECT_TRUE(over);
  EXPECT_NEAR(path_length(path), 6 * std::sqrt(2.0) + 1.0, 1e-9);
}

TEST(GridSearch, AStarReportsNoPathWhenWalledOff) {
  OccupancyGrid g = test::grid_from_ascii({
      "....#.....",
      "....#.....",
      "....#.....",
  });
  Costmap cm = bare_costmap(g);
  GridSearch s;
  std::vector<CellIndex> path;
  EXPECT_FALSE(s.astar(cm, {1, 1}, {8, 1}, &path));
  EXPECT_TRUE(path.empty());
}

TEST(GridSearch, InflationClosesAGapNarrowerThanTheRobot) {
  // A 0.4 m gap in a wall; the robot needs 2 x 0.35 m.
  OccupancyGrid g = test::grid_from_ascii({
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "##############....############",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
  });
  CostmapOptions o;
  Costmap cm(o);
  cm.update(g, {0, 0}, {0, 0});
  GridSearch s;
  std::vector<CellIndex> path;
  EXPECT_FALSE(s.astar(cm, {15, 1}, {15, 9}, &path));
  // Widen the gap to 1 m: now it passes.
  OccupancyGrid wide = test::grid_from_ascii({
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "##########..........##########",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
      "..............................",
  });
  Costmap cm2(o);
  cm2.update(wide, {0, 0}, {0, 0});
  EXPECT_TRUE(s.astar(cm2, {15, 1}, {15, 9}, &path));
}

TEST(GridSearch, AGoalSnapsToTheNearestTraversableCellOnItsOwnSideOfAWall) {
  // A goal in a gap too narrow for the robot, 0.3 m from a wall whose far
  // side is open: the traversable cell behind the wall (0.7 m away) is
  // nearer than any on the goal's side (1 m, out of the gap's mouth), but
  // a path there is a long way round and the goal is not in sight from it
  // (indoor 2's fountain: goals in the gap beside it sent HPHS into the
  // next room).
  std::vector<std::string> rows(21, std::string(30, '.'));
  for (int y = 0; y < 21; ++y) rows[y][15] = '#';              // the wall at x = 1.55 m
  for (int x = 4; x < 15; ++x) rows[7][x] = rows[13][x] = '#';  // the gap's sides, 0.5 m apart
  const OccupancyGrid g = test::grid_from_ascii(rows);
  const Costmap cm = test::costmap(g, 0.35, 0.8);
  const CellIndex goal{12, 10};
  CellIndex snapped;
  ASSERT_TRUE(GridSearch::nearest_traversable(cm, goal, 1.2, &snapped));
  EXPECT_LT(snapped.x, 4) << "snapped to " << snapped.x << ", " << snapped.y << ", not out of the gap's mouth";
  // Within 0.9 m only the cell behind the wall is traversable: no snap.
  EXPECT_FALSE(GridSearch::nearest_traversable(cm, goal, 0.9, &snapped));
}

TEST(GridSearch, DijkstraVisitsInOrderOfDistance) {
  OccupancyGrid g = test::grid_from_ascii({
      ".........",
      ".........",
      ".........",
  });
  Costmap cm = bare_costmap(g);
  GridSearch s;
  double last = -1.0;
  int visited = 0;
  s.dijkstra(cm, {0, 1}, 1e9, [&](CellIndex, double d) {
    EXPECT_GE(d, last);
    last = d;
    ++visited;
    return true;
  });
  EXPECT_EQ(visited, 27);
  EXPECT_NEAR(last, 0.1 * (7 + std::sqrt(2.0)), 1e-5);
}

// The flood takes the searches' steps, the escape from the inflation
// included: from a start inside the lethal zone it reaches exactly the
// cells a Dijkstra settles, and none behind the wall's closed gap.
TEST(GridSearch, ReachableIsWhatADijkstraSettles) {
  std::vector<std::string> rows(24, std::string(40, '.'));
  for (int y = 0; y < 24; ++y) rows[y][20] = '#';  // a wall with a gap too narrow for the robot
  rows[11][20] = rows[12][20] = '.';
  for (int x = 5; x < 12; ++x) rows[8][x] = '#';   // an obstacle the start stands near
  const OccupancyGrid g = test::grid_from_ascii(rows);
  const Costmap cm = test::costmap(g, 0.35, 0.8);
  // A start the robot stands on deep inside the lethal zone, beside the
  // obstacle: only the escape rule leads out.
  CellIndex lethal_start{-1, -1};
  int deepest = 1 << 30;
  for (int i = 0; i < g.width() * g.height(); ++i) {
    if (!cm.traversable_at(i) && cm.clear_at(i) && g.cell_at(i).x < 15 && cm.dist2_at(i) < deepest) {
      deepest = cm.dist2_at(i);
      lethal_start = g.cell_at(i);
    }
  }
  ASSERT_GE(lethal_start.x, 0);
  for (const CellIndex start : {lethal_start, CellIndex{3, 3}, CellIndex{30, 12}}) {
    GridSearch s;
    std::vector<int> settled, flooded;
    s.dijkstra(cm, start, 1e9, [&](CellIndex c, double) {
      settled.push_back(g.index(c));
      return true;
    });
    s.reachable(cm, start, [&](CellIndex c) {
      flooded.push_back(g.index(c));
      return true;
    });
    std::sort(settled.begin(), settled.end());
    std::sort(flooded.begin(), flooded.end());
    EXPECT_GT(flooded.size(), 100u);
    EXPECT_EQ(flooded, settled) << "from " << start.x << ", " << start.y;
    const bool left = start.x < 20;
    for (int i : flooded) EXPECT_EQ(g.cell_at(i).x < 20, left) << "through the closed gap";
  }
}

TEST(Navigation, DrivesAStraightPathAndReportsArrival) {
  OccupancyGrid g = test::grid_from_ascii(std::vector<std::string>(20, std::string(60, '.')));
  NavigationOptions o;
  Navigation nav(o);
  nav.map_updated(g, {0, 0}, {59, 19});
  nav.set_goal({5.0, 1.0}, false, /*goal_id=*/7);
  Pose2 pose{0.5, 1.0, 0.0};
  std::vector<NavEvent> events;
  double dt = 0.02;
  double v = 0.0;
  for (int i = 0; i < 1000 && events.empty(); ++i) {
    DriveCommand c = nav.update(pose, i * dt, &events);
    v = c.v_mps;
    EXPECT_LE(v, o.max_speed_mps + 1e-9);
    pose.x += v * std::cos(pose.yaw) * dt;
    pose.y += v * std::sin(pose.yaw) * dt;
    pose.yaw += c.w_radps * dt;
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
  EXPECT_EQ(events[0].goal_id, 7u) << "the report carries the goal's id back";
  EXPECT_NEAR(pose.y, 1.0, 0.1);
  EXPECT_FALSE(nav.active());
}

// A goal's own tolerance (PlannerDecision::tolerance_m, the oracle's
// viewpoints) replaces goal_tolerance_m for that goal only: the robot
// drives on until it is that close, off the straight line too.
TEST(Navigation, AGoalWithItsOwnToleranceIsReachedThatClose) {
  OccupancyGrid g = test::grid_from_ascii(std::vector<std::string>(40, std::string(60, '.')));
  NavigationOptions o;
  for (const double tolerance : {0.0, 0.1}) {
    Navigation nav(o);
    nav.map_updated(g, {0, 0}, {59, 39});
    const Vec2 goal{4.0, 2.5};
    nav.set_goal(goal, false, /*goal_id=*/1, tolerance);
    Pose2 pose{0.5, 1.0, 0.0};
    std::vector<NavEvent> events;
    const double dt = 0.02;
    for (int i = 0; i < 2000 && events.empty(); ++i) {
      DriveCommand c = nav.update(pose, i * dt, &events);
      pose.x += c.v_mps * std::cos(pose.yaw) * dt;
      pose.y += c.v_mps * std::sin(pose.yaw) * dt;
      pose.yaw += c.w_radps * dt;
    }
    ASSERT_EQ(events.size(), 1u) << "tolerance " << tolerance;
    EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
    const double left = distance(pose.position(), goal);
    if (tolerance > 0.0) {
      EXPECT_LT(left, tolerance);
    } else {
      EXPECT_LT(left, o.goal_tolerance_m);
      EXPECT_GT(left, 0.3) << "the default tolerance ends the drive early";
    }
  }
}

TEST(Navigation, ReportsAGoalBehindAWallAsUnreachable) {
  std::vector<std::string> rows(20, std::string(60, '.'));
  for (auto& r : rows) r[30] = '#';
  OccupancyGrid g = test::grid_from_ascii(rows);
  Navigation nav(NavigationOptions{});
  nav.map_updated(g, {0, 0}, {59, 19});
  nav.set_goal({5.0, 1.0});
  std::vector<NavEvent> events;
  nav.update({0.5, 1.0, 0.0}, 0.0, &events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kUnreachable);
}

TEST(Navigation, AWedgedRobotIsReportedEvenWhenTheGoalKeepsChanging) {
  // The robot pushes against something the map does not hold (a cart below
  // the LiDAR's lowest beam): it never moves. A planner that alternates
  // between two goals every 2 s must still hear, within a few stuck
  // windows, that they cannot be reached; a new goal does not reset the
  // robot's recoveries while it has not moved.
  OccupancyGrid g = test::grid_from_ascii(std::vector<std::string>(20, std::string(60, '.')));
  NavigationOptions o;
  Navigation nav(o);
  nav.map_updated(g, {0, 0}, {59, 19});
  const Pose2 pose{0.5, 1.0, 0.0};
  const Vec2 goals[2] = {{5.0, 1.0}, {5.0, 1.6}};
  std::vector<NavEvent> events;
  const double dt = 0.02;
  double reported_at = -1.0;
  for (int i = 0; i < 3000 && reported_at < 0.0; ++i) {
    if (i % 100 == 0) nav.set_goal(goals[(i / 100) % 2]);
    nav.update(pose, i * dt, &events);
    for (const NavEvent& e : events) {
      if (e.kind == NavEvent::Kind::kUnreachable) reported_at = i * dt;
    }
    events.clear();
  }
  ASSERT_GE(reported_at, 0.0) << "the wedged robot was never reported";
  EXPECT_LE(reported_at, (o.max_recoveries + 2) * (o.stuck_window_s + o.recovery_backoff_s + o.recovery_turn_s));
}

// Drives nav with the robot's limits (speed, yaw rate, accelerations, as
// sim/truth/physics.cc applies them) until it reports; returns the smallest
// distance from the robot's centre to an occupied cell's square.
double drive(Navigation* nav, const OccupancyGrid& g, Pose2* pose, std::vector<NavEvent>* events, int steps) {
  const double dt = 0.02, a = 2.5, wa = deg_to_rad(360.0), w_max = deg_to_rad(90.0);
  double v = 0.0, w = 0.0, closest = 1e9;
  for (int i = 0; i < steps && events->empty(); ++i) {
    DriveCommand c = nav->update(*pose, i * dt, events);
    v = std::clamp(std::clamp(c.v_mps, -2.0, 2.0), v - a * dt, v + a * dt);
    w = std::clamp(std::clamp(c.w_radps, -w_max, w_max), w - wa * dt, w + wa * dt);
    pose->x += v * std::cos(pose->yaw) * dt;
    pose->y += v * std::sin(pose->yaw) * dt;
    pose->yaw = wrap_angle(pose->yaw + w * dt);
    const CellIndex c0 = g.cell_of(pose->position());
    for (int dy = -8; dy <= 8; ++dy) {
      for (int dx = -8; dx <= 8; ++dx) {
        const CellIndex q{c0.x + dx, c0.y + dy};
        if (g.state(q) != CellState::kOccupied) continue;
        const double x0 = q.x * 0.1, y0 = q.y * 0.1;
        const double ex = std::max({x0 - pose->x, 0.0, pose->x - x0 - 0.1});
        const double ey = std::max({y0 - pose->y, 0.0, pose->y - y0 - 0.1});
        closest = std::min(closest, std::hypot(ex, ey));
      }
    }
  }
  return closest;
}

TEST(Navigation, TheArcCheckedIsTheOneTheRobotDrives) {
  // A Jackal's limits: 2 m/s and 229 deg/s, but 2.5 m/s^2 and 360 deg/s^2.
  // Rolling at 2 m/s it is given the slow, sharp turn (0.25 m/s, -2 rad/s)
  // navigation chose on a soak world before it touched a mapped wall: that
  // command's circle, 0.125 m in radius, stays within 0.25 m of the robot,
  // but the robot, braking, drives 0.8 m while its yaw rate builds up.
  NavigationOptions o;
  o.max_speed_mps = 2.0;
  o.max_yaw_rate_dps = 229.0;
  o.max_accel_mps2 = 2.5;
  o.max_yaw_accel_dps2 = 360.0;
  const DriveCommand cmd{0.25, -2.0};
  std::vector<Pose2> checked;
  EXPECT_TRUE(drive_arc({0.0, 0.0, 0.0}, 2.0, 0.0, cmd, o, 0.05, [&](const Pose2& q) {
    checked.push_back(q);
    return true;
  }));
  ASSERT_FALSE(checked.empty());
  double farthest = 0.0;
  for (const Pose2& q : checked) farthest = std::max(farthest, std::hypot(q.x, q.y));
  EXPECT_GT(farthest, 0.7) << "the arc checked is the commanded circle, not the one driven";
  // The same law, integrated finely here: the robot stops where the check
  // says (the last 0.1 m are the margin beyond the stop).
  double v = 2.0, w = 0.0, t = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
  const double dt = 1e-4, kappa = cmd.w_radps / cmd.v_mps, w_max = deg_to_rad(o.max_yaw_rate_dps);
  while (t < o.arc_check_s || v > 1e-3) {
    const bool braking = t >= o.arc_check_s;
    v = std::clamp(braking ? 0.0 : cmd.v_mps, v - o.max_accel_mps2 * dt, v + o.max_accel_mps2 * dt);
    const double wc = std::clamp(braking ? kappa * v : cmd.w_radps, -w_max, w_max);
    w = std::clamp(wc, w - deg_to_rad(o.max_yaw_accel_dps2) * dt, w + deg_to_rad(o.max_yaw_accel_dps2) * dt);
    x += v * std::cos(yaw) * dt;
    y += v * std::sin(yaw) * dt;
    yaw += w * dt;
    t += dt;
  }
  const Pose2& end = checked.back();
  EXPECT_NEAR(std::hypot(end.x - x, end.y - y), 0.1, 0.03);
  // The check stops at the first pose it is refused, and says so.
  int seen = 0;
  EXPECT_FALSE(drive_arc({0.0, 0.0, 0.0}, 2.0, 0.0, cmd, o, 0.05, [&](const Pose2& q) {
    ++seen;
    return q.x < 0.3;
  }));
  EXPECT_LT(seen, static_cast<int>(checked.size()));
  // Backing off from rest: every pose lies behind the start.
  EXPECT_TRUE(drive_arc({0.0, 0.0, 0.0}, 0.0, 0.0, {-0.3, 0.0}, o, 0.05, [&](const Pose2& q) {
    EXPECT_LT(q.x, 1e-9);
    EXPECT_NEAR(q.y, 0.0, 1e-9);
    return true;
  }));
}

TEST(Navigation, DoesNotTouchAMappedCorner) {
  // A 2 m x 3 m block rises from the bottom edge; the goal lies behind it,
  // so the path turns around its top corner at (4, 3).
  std::vector<std::string> rows(60, std::string(80, '.'));
  for (int y = 0; y < 30; ++y) {
    for (int x = 20; x < 40; ++x) rows[59 - y][x] = '#';
  }
  OccupancyGrid g = test::grid_from_ascii(rows);
  for (double start_y : {1.0, 2.5}) {
    Navigation nav(NavigationOptions{});
    nav.map_updated(g, {0, 0}, {79, 59});
    nav.set_goal({5.5, 1.0});
    Pose2 pose{1.0, start_y, 0.0};
    std::vector<NavEvent> events;
    double closest = drive(&nav, g, &pose, &events, 5000);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
    EXPECT_GT(closest, 0.3) << "the body (0.3 m) touched the block, start y " << start_y;
  }
}

TEST(Navigation, PassesACorridorAsWideAsTheRobotPlusTwentyCentimetres) {
  // A corridor 0.8 m wide (the robot's 0.6 m plus 0.2 m), 4 m long.
  std::vector<std::string> rows(30, std::string(60, '.'));
  for (int y = 0; y < 30; ++y) {
    if (y >= 11 && y < 19) continue;
    for (int x = 10; x < 50; ++x) rows[29 - y][x] = '#';
  }
  OccupancyGrid g = test::grid_from_ascii(rows);
  Navigation nav(NavigationOptions{});
  nav.map_updated(g, {0, 0}, {59, 29});
  nav.set_goal({5.5, 1.5});
  Pose2 pose{0.5, 1.5, 0.3};
  std::vector<NavEvent> events;
  double closest = drive(&nav, g, &pose, &events, 5000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
  EXPECT_GT(closest, 0.3);
}

TEST(Navigation, EntersADoorAndCorridorWhoseMappedWidthIsTheRobotPlusOneCell) {
  // A 0.8 m-wide corridor maps as 7 free rows (0.7 m) when its faces fall
  // inside the wall cells: the robot's 0.6 m plus one cell. It opens in a
  // wall across a hall, so the robot arrives from the side and turns in.
  for (const Pose2 start : {Pose2{1.0, 5.0, -1.2}, Pose2{1.0, 0.6, 0.8}, Pose2{2.5, 4.0, -2.5}}) {
    std::vector<std::string> rows(60, std::string(90, '.'));
    for (int y = 0; y < 60; ++y) {
      for (int x = 40; x < 42; ++x) {
        if (y < 20 || y >= 27) rows[59 - y][x] = '#';
      }
      // The corridor's walls, 3 m long behind the door.
      if (y == 19 || y == 27) {
        for (int x = 42; x < 72; ++x) rows[59 - y][x] = '#';
      }
    }
    OccupancyGrid g = test::grid_from_ascii(rows);
    Navigation nav(NavigationOptions{});
    nav.map_updated(g, {0, 0}, {89, 59});
    nav.set_goal({8.5, 2.35});
    Pose2 pose = start;
    std::vector<NavEvent> events;
    double closest = drive(&nav, g, &pose, &events, 3000);
    ASSERT_EQ(events.size(), 1u) << "start " << start.x << ", " << start.y << ": no event in 60 s";
    EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached)
        << "start " << start.x << ", " << start.y << " ended at " << pose.x << ", " << pose.y;
    EXPECT_GT(closest, 0.3);
  }
}

// A TurtleBot3-sized robot (0.105 m body, 0.2 m lethal radius) drives
// through a 0.5 m gap in a wall. The map then closes the gap to 0.3 m (as
// the 0.1 m cells drew a 0.34 m slit of generated hazards world 135 two
// cells wide once its posts were mapped): the body still fits, but no cell
// of the gap is farther than the lethal radius from a wall. Navigation brings the robot back the way it came instead of
// reporting every goal on the other side unreachable (the Burger gave up
// there at 39.4 %).
TEST(Navigation, LeavesTheWayItCameThroughAPassageItsMapHasSinceClosed) {
  auto wall = [](int gap_lo, int gap_hi) {
    std::vector<std::string> rows(60, std::string(90, '.'));
    for (int y = 0; y < 60; ++y) {
      for (int x = 40; x < 42; ++x) {
        if (y < gap_lo || y > gap_hi) rows[59 - y][x] = '#';
      }
    }
    return test::grid_from_ascii(rows);
  };
  NavigationOptions o;
  o.max_speed_mps = 0.22;
  o.costmap.lethal_radius_m = 0.2;
  o.costmap.soft_radius_m = 0.6;
  o.costmap.body_radius_m = 0.105;
  o.costmap.escape_radius_m = 0.6;
  const OccupancyGrid open = wall(28, 32), closed = wall(29, 31);
  Navigation nav(o);
  nav.map_updated(open, {0, 0}, {89, 59});
  nav.set_goal({6.0, 3.0});
  Pose2 pose{2.0, 3.0, 0.0};
  std::vector<NavEvent> events;
  drive(&nav, open, &pose, &events, 6000);
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].kind, NavEvent::Kind::kReached);

  nav.map_updated(closed, {0, 0}, {89, 59});
  nav.set_goal({2.0, 3.0});
  events.clear();
  drive(&nav, closed, &pose, &events, 6000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached) << "ended at " << pose.x << ", " << pose.y;

  // A robot that never came through has no way back.
  Navigation fresh(o);
  fresh.map_updated(closed, {0, 0}, {89, 59});
  fresh.set_goal({2.0, 3.0});
  events.clear();
  fresh.update({6.0, 3.0, kPi}, 0.0, &events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kUnreachable);
}

// A wall at x = 4.0-4.2 m with a 0.4 m slit at y = 2.8-3.2 m; behind it
// an unknown room (9 x 6 m map, 0.1 m cells). rows[59 - y][x] is cell (x, y).
std::vector<std::string> slit_room_rows() {
  std::vector<std::string> rows(60, std::string(90, '.'));
  for (int y = 0; y < 60; ++y) {
    for (int x = 40; x < 42; ++x) {
      if (y < 28 || y >= 32) rows[59 - y][x] = '#';
    }
    for (int x = 42; x < 90; ++x) rows[59 - y][x] = '?';
  }
  return rows;
}
OccupancyGrid slit_room() { return test::grid_from_ascii(slit_room_rows()); }

// The line from the robot to the goal crosses the wall inside the slit.
bool sees_through_the_slit(const Pose2& pose, Vec2 goal) {
  const double y_at_wall = pose.y + (goal.y - pose.y) * (4.1 - pose.x) / (goal.x - pose.x);
  return y_at_wall > 2.8 && y_at_wall < 3.2;
}

// slit_room() with a block just past the slit, above it (x 4.3-5.0 m,
// y 3.2-4.5 m): a look from below, along the diagonal through the slit,
// ends at the block; a look along the wall's normal sees the room's depth.
TEST(Navigation, ALookIsTakenFromTheViewPointThatCouldMapTheMost) {
  std::vector<std::string> rows = slit_room_rows();
  for (int y = 32; y < 45; ++y) {
    for (int x = 43; x < 50; ++x) rows[59 - y][x] = '#';
  }
  const OccupancyGrid g = test::grid_from_ascii(rows);
  const Vec2 goal{4.35, 3.0};
  auto stop_angle_deg = [&](double slack_m) {
    NavigationOptions o;
    o.view_point_slack_m = slack_m;
    Navigation nav(o);
    nav.map_updated(g, {0, 0}, {89, 59});
    nav.set_goal(goal, /*look=*/true);
    Pose2 pose{1.0, 1.0, 0.0};
    std::vector<NavEvent> events;
    drive(&nav, g, &pose, &events, 3000);
    EXPECT_EQ(events.size(), 1u);
    if (!events.empty()) {
      EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
    }
    EXPECT_TRUE(sees_through_the_slit(pose, goal)) << pose.x << ", " << pose.y;
    return std::atan2(goal.y - pose.y, goal.x - pose.x) * 180.0 / kPi;
  };
  const double nearest = stop_angle_deg(0.0), best = stop_angle_deg(NavigationOptions{}.view_point_slack_m);
  // The nearest view point looks up the diagonal (about 32 deg), the one
  // taken looks along the normal (about 5 deg).
  EXPECT_LT(std::abs(best), 15.0) << "nearest " << nearest;
  EXPECT_GT(std::abs(nearest), 20.0) << "taken " << best;
}

TEST(Navigation, LooksThroughASlitAtAGoalNoPathReaches) {
  // slit_room(): a goal in the room has no path (the slit is narrower
  // than the robot), but it can be looked at through the slit: navigation
  // drives to a free cell in line of sight and reports the goal reached.
  OccupancyGrid g = slit_room();
  Navigation nav(NavigationOptions{});
  nav.map_updated(g, {0, 0}, {89, 59});
  const Vec2 goal{7.0, 4.5};
  nav.set_goal(goal, /*look=*/true);
  Pose2 pose{1.0, 1.0, 0.0};
  std::vector<NavEvent> events;
  double closest = drive(&nav, g, &pose, &events, 3000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
  EXPECT_GT(closest, 0.3);
  // From where it stopped the goal lies within range, and the line to it
  // passes through the slit.
  EXPECT_LT(distance(pose.position(), goal), NavigationOptions{}.view_point_range_m);
  EXPECT_TRUE(sees_through_the_slit(pose, goal)) << pose.x << ", " << pose.y;

  // A goal not marked for a look, or with view points off, is unreachable.
  NavigationOptions off;
  off.view_point_range_m = 0.0;
  Navigation plain(off);
  plain.map_updated(g, {0, 0}, {89, 59});
  plain.set_goal(goal, /*look=*/true);
  pose = {1.0, 1.0, 0.0};
  events.clear();
  drive(&plain, g, &pose, &events, 3000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kUnreachable);
  Navigation unmarked{NavigationOptions{}};
  unmarked.map_updated(g, {0, 0}, {89, 59});
  unmarked.set_goal(goal);
  pose = {1.0, 1.0, 0.0};
  events.clear();
  drive(&unmarked, g, &pose, &events, 3000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kUnreachable);
}

TEST(Navigation, ALookIsNotTakenFromWhereTheRobotAlreadyStands) {
  // slit_room(), the robot standing where the line to the goal
  // passes through the slit. Its scan from there is in the map already, so
  // a look from its own cell maps nothing: navigation must drive to
  // another view point (before, the look was "reached" at once, goal after
  // goal, and the room behind the slit stayed one fan; hazards worlds).
  OccupancyGrid g = slit_room();
  Navigation nav(NavigationOptions{});
  nav.map_updated(g, {0, 0}, {89, 59});
  const Vec2 goal{7.0, 4.5};
  const Pose2 start{2.05, 2.05, 0.0};  // the line to the goal crosses x = 4.1 at y = 3.05
  nav.set_goal(goal, /*look=*/true);
  Pose2 pose = start;
  std::vector<NavEvent> events;
  drive(&nav, g, &pose, &events, 3000);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, NavEvent::Kind::kReached);
  EXPECT_GT(distance(pose.position(), start.position()), 0.5 * NavigationOptions{}.goal_tolerance_m);
  EXPECT_TRUE(sees_through_the_slit(pose, goal)) << pose.x << ", " << pose.y;
}


// The re-plan policy: a held path is searched again only when the map
// changes in its corridor (at most every replan_period_s), not every period.
TEST(Navigation, ReplansWhenTheCorridorChangesNotEveryPeriod) {
  OccupancyGrid g = test::grid_from_ascii(std::vector<std::string>(20, std::string(60, '.')));
  auto replans_after = [&](bool periodic, const std::vector<CellChange>& changes) {
    NavigationOptions o;
    o.periodic_replan = periodic;
    Navigation nav(o);
    nav.map_updated(g, {0, 0}, {59, 19});
    nav.set_goal({5.0, 1.0});
    const Pose2 pose{0.5, 1.0, 0.0};  // held still, short of the stuck window
    std::vector<NavEvent> events;
    for (int i = 0; i <= 35; ++i) {
      if (i == 5) nav.map_updated(g, changes);
      nav.update(pose, 0.1 * i, &events);
    }
    EXPECT_TRUE(events.empty());
    return nav.replans();
  };
  // The path runs along row 10 (y = 1.0 m); the soft radius is 8 cells.
  const CellIndex ahead{30, 13};  // 0.3 m beside the path ahead
  const CellIndex far{30, 19};    // 0.9 m beside it
  EXPECT_EQ(replans_after(false, {}), 1);
  EXPECT_EQ(replans_after(false, {{far, CellState::kUnknown, CellState::kFree}}), 1);
  EXPECT_EQ(replans_after(false, {{ahead, CellState::kUnknown, CellState::kFree}}), 2);
  // The old policy: A* at 0, 1, 2 and 3 s whatever changed.
  EXPECT_EQ(replans_after(true, {}), 4);
}

// The one search under every planner: on an open grid, Dijkstra's costs are
// octile distances; a blocked step (here the oracle's "no diagonal between
// two blocked cells") is never taken; settle() stopping the search leaves
// the cells beyond it unsettled; and cells settle in order of cost.
TEST(BestFirst, DijkstraSettlesInCostOrderAndHonoursTheStepRule) {
  const int w = 7, h = 5;
  BestFirst search;
  auto zero = [](int, int) { return 0.0f; };
  std::vector<float> order;
  search.run(
      w, h, 0, 0.0f, [](int, int, int k) { return kNeighbourStep[k]; }, zero,
      [&](int, float g) {
        order.push_back(g);
        return true;
      });
  EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));
  EXPECT_EQ(order.size(), static_cast<size_t>(w * h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      ASSERT_TRUE(search.settled(y * w + x));
      EXPECT_NEAR(search.cost(y * w + x), std::max(x, y) + (std::sqrt(2.0) - 1.0) * std::min(x, y), 1e-5);
    }
  }
  // Cells (1, 0) and (0, 1) blocked: the only way from (0, 0) to (1, 1)
  // would be the diagonal between them, which the rule forbids.
  std::vector<uint8_t> pass(w * h, 1);
  pass[1] = pass[w] = 0;
  search.run(
      w, h, 0, 0.0f,
      [&](int i, int j, int k) {
        if (!pass[j]) return -1.0f;
        if (k >= 4 && !pass[i + kNeighbourDx[k]] && !pass[i + kNeighbourDy[k] * w]) return -1.0f;
        return kNeighbourStep[k];
      },
      zero, [](int, float) { return true; });
  EXPECT_TRUE(search.settled(0));
  EXPECT_FALSE(search.settled(w + 1));
  // Stopping at the first cell settled at cost >= 2 leaves the far corner.
  search.run(
      w, h, 0, 0.0f, [](int, int, int k) { return kNeighbourStep[k]; }, zero,
      [](int, float g) { return g < 2.0f; });
  EXPECT_TRUE(search.settled(1));
  EXPECT_FALSE(search.settled(w * h - 1));
}

// A* and Dijkstra agree: the length A* finds to every cell of a walled
// grid is the cost Dijkstra settles it at.
TEST(BestFirst, AStarFindsTheCostDijkstraSettles) {
  OccupancyGrid g = test::grid_from_ascii({
      "............",
      ".####.......",
      "....#..###..",
      "....#....#..",
      "..###....#..",
      "............",
  });
  Costmap cm = bare_costmap(g);
  GridSearch s;
  const CellIndex start{0, 0};
  std::vector<std::pair<CellIndex, double>> settled;
  s.dijkstra(cm, start, 1e9, [&](CellIndex c, double d) {
    settled.push_back({c, d});
    return true;
  });
  ASSERT_GT(settled.size(), 40u);
  for (const auto& [c, d] : settled) {
    std::vector<CellIndex> path;
    ASSERT_TRUE(s.astar(cm, start, c, &path));
    EXPECT_NEAR(path_length(path) * g.resolution(), d, 1e-4) << c.x << "," << c.y;
  }
}

// A* stops a search early when the flood it runs backwards from the goal
// runs dry (the goal is cut off). On random rooms with pockets, with the
// robot's start in the inflation now and then (the escape steps), A*
// finds a path exactly when Dijkstra from the start settles the goal, and
// one of Dijkstra's length.
TEST(GridSearch, AStarFindsAPathExactlyWhenTheGoalIsReachable) {
  std::mt19937 rng(11);
  int reached = 0, cut_off = 0, escapes = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::string> rows(30, std::string(40, '.'));
    std::uniform_int_distribution<int> x(0, 39), y(0, 29), len(2, 9);
    for (int k = 0; k < 12; ++k) {  // walls, some closing a pocket against another
      const int x0 = x(rng), y0 = y(rng), n = len(rng);
      const bool across = k % 2 == 0;
      for (int i = 0; i < n; ++i) {
        const int xx = across ? std::min(39, x0 + i) : x0, yy = across ? y0 : std::min(29, y0 + i);
        rows[yy][xx] = '#';
      }
    }
    std::vector<CellIndex> boxes;  // closed boxes: goals inside them are cut off
    for (int k = 0; k < 3; ++k) {
      const int x0 = std::min(33, x(rng)), y0 = std::min(23, y(rng));
      for (int i = 0; i <= 6; ++i) rows[y0][x0 + i] = rows[y0 + 6][x0 + i] = rows[y0 + i][x0] = rows[y0 + i][x0 + 6] = '#';
      boxes.push_back({x0 + 3, 29 - (y0 + 3)});  // rows run down from y = 29
    }
    const OccupancyGrid g = test::grid_from_ascii(rows);
    // Odd trials: a lethal radius beyond the body's, so that a start may be
    // lethal yet clear (the escape steps out of the inflation).
    const Costmap cm = test::costmap(g, trial % 2 ? 0.6 : 0.15, 0.8);
    GridSearch s;
    for (int q = 0; q < 30; ++q) {
      const CellIndex start{x(rng), y(rng)};
      // Every third goal in a box's middle (another box may have cut it open).
      const CellIndex goal = q % 3 == 0 ? boxes[q % boxes.size()] : CellIndex{x(rng), y(rng)};
      const int si = g.index(start), gi = g.index(goal);
      if (!cm.clear_at(si) || !cm.traversable_at(gi)) continue;
      double settled = -1.0;
      s.dijkstra(cm, start, 1e9, [&](CellIndex c, double d) {
        if (c == goal) settled = d;
        return c != goal;
      });
      std::vector<CellIndex> path;
      const bool found = s.astar(cm, start, goal, &path);
      EXPECT_EQ(found, settled >= 0.0) << "trial " << trial << " (" << start.x << "," << start.y << ") -> ("
                                       << goal.x << "," << goal.y << ")";
      if (found && settled >= 0.0) {
        double cost = 0.0;
        for (size_t i = 1; i < path.size(); ++i) {
          const int k = std::abs(path[i].x - path[i - 1].x) + std::abs(path[i].y - path[i - 1].y) == 2 ? 4 : 0;
          cost += kNeighbourStep[k] * (1.0 + cm.extra_cost_at(g.index(path[i])));
        }
        EXPECT_NEAR(cost * g.resolution(), settled, 1e-3) << "trial " << trial;
      }
      (found ? reached : cut_off)++;
      escapes += found && !cm.traversable_at(si);
    }
  }
  // Both answers occur often enough to mean something.
  EXPECT_GT(reached, 100);
  EXPECT_GT(cut_off, 40);
  EXPECT_GT(escapes, 10);
}

}  // namespace
}  // namespace hphs
