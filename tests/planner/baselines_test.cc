// The baselines' shared pieces (tours, line of sight, set cover) and the
// oracle, TDLE and TARE planners on small scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "app/robot_profile.h"
#include "app/runner.h"
#include "planner/common/coverage.h"
#include "planner/common/tour.h"
#include "planner/navigation/costmap.h"
#include "planner/oracle/oracle_planner.h"
#include "planner/tdle/tdle_planner.h"
#include "sim/truth/generate.h"
#include "test_util.h"

namespace hphs {
namespace {

DistanceMatrix euclidean(const std::vector<Vec2>& p) {
  DistanceMatrix d(p.size(), std::vector<double>(p.size()));
  for (size_t a = 0; a < p.size(); ++a) {
    for (size_t b = 0; b < p.size(); ++b) d[a][b] = distance(p[a], p[b]);
  }
  return d;
}

std::vector<Vec2> random_points(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  std::vector<Vec2> p(n);
  for (Vec2& q : p) q = {u(rng), u(rng)};
  return p;
}

TEST(Tour, ImprovementNeverLengthensATourAndKeepsItsEnds) {
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    std::vector<Vec2> p = random_points(12, seed);
    DistanceMatrix d = euclidean(p);
    std::vector<int> order(12);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), std::mt19937_64(seed));
    for (bool fixed : {false, true}) {
      std::vector<int> o = order;
      const int last = o.back();
      double before = tour_length(o, d);
      improve_two_opt(&o, d, fixed);
      double mid = tour_length(o, d);
      improve_or_opt(&o, d, fixed);
      double after = tour_length(o, d);
      EXPECT_LE(mid, before + 1e-9);
      EXPECT_LE(after, mid + 1e-9);
      EXPECT_EQ(o[0], 0);
      if (fixed) {
        EXPECT_EQ(o.back(), last);
      }
      std::vector<int> sorted = o;
      std::sort(sorted.begin(), sorted.end());
      for (int k = 0; k < 12; ++k) EXPECT_EQ(sorted[k], k);  // still a permutation
    }
  }
}

// Distances from separate searches differ by direction (the oracle's come
// from one float Dijkstra per view point). Improvement must still end and
// never lengthen the tour as it is driven: a move that reverses a run is
// judged with the run's own edges reversed (the oracle's tour on a Waffle
// Pi maze was improved for ever before).
TEST(Tour, ImprovementEndsAndNeverLengthensAnAsymmetricTour) {
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    std::vector<Vec2> p = random_points(12, 500 + seed);
    DistanceMatrix d = euclidean(p);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> stretch(1.0, 1.3);
    for (auto& row : d) {
      for (double& x : row) x *= stretch(rng);
    }
    std::vector<int> order(12);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), rng);
    for (bool fixed : {false, true}) {
      std::vector<int> o = order;
      const double before = tour_length(o, d);
      improve_two_opt(&o, d, fixed);
      const double mid = tour_length(o, d);
      improve_or_opt(&o, d, fixed);
      const double after = tour_length(o, d);
      EXPECT_LE(mid, before + 1e-9) << seed;
      EXPECT_LE(after, mid + 1e-9) << seed;
    }
    const std::vector<int> t = plan_tour(d);
    EXPECT_EQ(t.size(), 12u);
  }
}

TEST(Tour, PlannedTourMatchesBruteForceOnSmallInstances) {
  // Open tours from node 0 over 7 points: compare with all 6! orders; and
  // a pinned end stays last.
  int optimal = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::vector<Vec2> p = random_points(7, 100 + seed);
    DistanceMatrix d = euclidean(p);
    std::vector<int> rest{1, 2, 3, 4, 5, 6};
    double best = 1e18;
    do {
      std::vector<int> o{0};
      o.insert(o.end(), rest.begin(), rest.end());
      best = std::min(best, tour_length(o, d));
    } while (std::next_permutation(rest.begin(), rest.end()));
    std::vector<int> t = plan_tour(d);
    ASSERT_EQ(t.size(), 7u);
    EXPECT_LE(tour_length(t, d), 1.15 * best) << seed;
    optimal += tour_length(t, d) <= best + 1e-9;
    std::vector<int> pinned = plan_tour(d, 3);
    EXPECT_EQ(pinned.back(), 3);
    EXPECT_EQ(pinned.front(), 0);
  }
  EXPECT_GE(optimal, 16);  // 2-opt + Or-opt find the optimum on most
}

TEST(Coverage, WallsBlockTheLineOfSight) {
  // 20 x 20 raster, a wall at x = 10 except a gap at y = 10.
  SightRaster r;
  r.width = r.height = 20;
  r.blocked.assign(400, 0);
  for (int y = 0; y < 20; ++y) r.blocked[y * 20 + 10] = y != 10;
  std::vector<int> seen;
  std::vector<uint32_t> stamp;
  uint32_t id = 0;
  visible_cells(r, 5, 10, 30, 720, &seen, &stamp, &id);
  auto has = [&](int x, int y) { return std::find(seen.begin(), seen.end(), y * 20 + x) != seen.end(); };
  EXPECT_TRUE(has(5, 10));
  EXPECT_TRUE(has(10, 3));    // the wall itself is seen
  EXPECT_TRUE(has(15, 10));   // through the gap
  EXPECT_FALSE(has(15, 2));   // behind the wall
  visible_cells(r, 5, 10, 3, 720, &seen, &stamp, &id);
  EXPECT_FALSE(has(9, 10));   // beyond the range
}

TEST(Coverage, GreedyCoverTakesTheBiggestGainFirstAndStopsWhenCovered) {
  std::vector<std::vector<int>> sets = {{0, 1}, {0, 1, 2, 3}, {4}, {3, 4}, {2}};
  std::vector<int> c = greedy_cover(sets, 5, 1, 1.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], 1);
  EXPECT_EQ(c[1], 2);  // {4} and {3, 4} both add one; the lower index wins
  EXPECT_EQ(greedy_cover(sets, 5, 3, 1.0).size(), 1u);  // later gains below min_gain
}

// Explores a small two-room scene to the end with the named planner.
void expect_explores(const std::string& planner) {
  World w = load_world("tests/fuzz/corpus/world/furniture.yaml");
  RunConfig config;
  config.sim.max_time_s = 600;
  RunResult r = run_exploration(w, config, planner, 1);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete) << planner;
  EXPECT_GE(r.summary.completion, 0.97) << planner;
}

// Soak world i (test::soak_world, seed i, as scripts/soak.sh runs it)
// explored with the named planner ends complete at 99 % or more.
void expect_finishes_soak_world(const std::string& planner, int i) {
  RunConfig config;
  config.sim.max_time_s = 1200;
  RunResult r = run_exploration(test::soak_world(i), config, planner, static_cast<uint64_t>(i));
  EXPECT_EQ(r.summary.status, RunStatus::kComplete) << status_name(r.summary.status);
  EXPECT_GE(r.summary.completion, 0.99);
}

TEST(Oracle, ExploresASmallSceneAndTravelsLessThanFrontierOnTheMaze) {
  expect_explores("oracle");
  // Its tour of the paper's maze is a reference: shorter than the frontier
  // baseline's path on the same scene and seed.
  World maze = load_world("worlds/maze.yaml");
  RunConfig config;
  RunResult o = run_exploration(maze, config, "oracle", 1);
  RunResult f = run_exploration(maze, config, "frontier", 1);
  EXPECT_EQ(o.summary.status, RunStatus::kComplete);
  EXPECT_GE(o.summary.completion, 0.99);
  EXPECT_LT(o.summary.distance_m, f.summary.distance_m);
}

// The Jackal's hazards soak world 129 (as scripts/soak.sh makes it for the
// jackal_vlp16 preset): the corridor 0.2 to 0.4 m wider than the robot
// opens off the hall. Arriving at its mouth off its axis, the robot found
// no arc clear, turned on the spot towards the next path point, which
// faced it to the wall, and stood there; every viewpoint past the
// corridor was reported unreachable and the oracle ended stuck at 40 %.
TEST(Oracle, AJackalEntersTheHazardsCorridorOffItsAxis) {
  GenerateOptions g;
  g.kind = "hazards";
  g.seed = 129;
  g.width_m = 15 + (129 * 7) % 26;
  g.height_m = 12 + (129 * 5) % 19;
  ConfigSources sources;
  g.robot_radius_m = load_run_config("jackal_vlp16", {}, &sources).robot.radius_m;
  const World world = generate_world(g);
  const RunConfig config = load_run_config("jackal_vlp16", {}, &sources, world.bounds().area());
  RunResult r = run_exploration(world, config, "oracle", 129);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete) << status_name(r.summary.status);
  EXPECT_GE(r.summary.completion, 0.99);
}

// The same fallback, the other way round: on indoor 2, seed 3, a Jackal
// turned towards the look-ahead point (and no further) when no arc was
// clear stood facing it for the rest of the run; every goal was reported
// unreachable and HPHS gave up at 34 %.
TEST(Oracle, AJackalWithNoArcClearTurnsUntilOneIs) {
  const World world = load_world("worlds/indoor_2.yaml");
  ConfigSources sources;
  const RunConfig config = load_run_config("jackal_vlp16", {"configs/hphs.yaml"}, &sources, world.bounds().area());
  RunResult r = run_exploration(world, config, "hphs", 3);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete) << status_name(r.summary.status);
  EXPECT_GE(r.summary.completion, 0.99);
}

// A 50 m hall: most viewpoints lie beyond the map's first window (the
// robot maps 10 m, the window pads 6.4 m), and at its far end a corridor
// 0.9 m wide (0.3 m wider than the robot) leads to a room. The oracle must
// get there through intermediate goals and finish at >= 0.99.
TEST(Oracle, ReachesViewpointsOutsideTheMapWindowAndThroughANarrowCorridor) {
  World w;
  w.name = "long_hall";
  w.start = {0.0, 0.0, 0.0};
  w.primitives = {test::box(-1.2, -2.2, 50.2, -2.0), test::box(-1.2, 2.0, 44.55, 2.2),
                  test::box(45.45, 2.0, 50.2, 2.2), test::box(-1.2, -2.0, -1.0, 2.0),
                  test::box(50.0, -2.0, 50.2, 2.0),
                  // the corridor and the room at its end
                  test::box(44.35, 2.2, 44.55, 8.0), test::box(45.45, 2.2, 45.65, 8.0),
                  test::box(42.8, 7.8, 44.55, 8.0), test::box(45.45, 7.8, 47.2, 8.0),
                  test::box(42.8, 12.0, 47.2, 12.2), test::box(42.8, 8.0, 43.0, 12.0),
                  test::box(47.0, 8.0, 47.2, 12.0)};
  RunConfig config;
  config.sim.max_time_s = 600;
  RunResult r = run_exploration(w, config, "oracle", 1);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete);
  EXPECT_GE(r.summary.completion, 0.99);
  // The room behind the corridor was mapped.
  EXPECT_EQ(r.map.state(r.map.cell_of({45.0, 10.0})), CellState::kFree);
}

// A 4 m room whose far part lies behind a wall with a 0.5 m slit (the
// robot is 0.6 m wide): seen only through the slit.
World room_behind_a_slit() {
  World w = test::square_room(4.0);
  w.start = {0.0, -2.0, 0.0};
  w.primitives.push_back(test::box(-4.0, 0.9, -0.25, 1.1));
  w.primitives.push_back(test::box(0.25, 0.9, 4.0, 1.1));
  return w;
}

TEST(Oracle, NeverClaimsDoneBelowItsFinishCompletion) {
  // A room beyond a gap narrower than the robot: unreachable, seen only
  // through the gap. The observable region excludes what no pose sees; the
  // edges of the view cone are seen only from poses closer to the gap than
  // navigation's goal tolerance brings the robot, so the oracle may fall
  // short: then it must not say "complete".
  const World w = room_behind_a_slit();
  RunConfig config;
  config.sim.max_time_s = 300;
  config.sim.stuck_timeout_s = 20;
  RunResult r = run_exploration(w, config, "oracle", 1);
  EXPECT_EQ(r.summary.status == RunStatus::kComplete, r.summary.completion >= 0.99) << status_name(r.summary.status);
  EXPECT_GE(r.summary.completion, 0.95);
  EXPECT_LT(r.summary.gt_area_m2, r.summary.free_area_m2 - 5.0);
  EXPECT_LT(r.summary.completion_free, r.summary.completion - 0.1);
}

// The hazards world of seed 9 as scripts/soak.sh makes it (26 x 19 m): the
// room behind its slit is seen only from afar, through the slit. The
// viewpoints' predicted sight (360 rays from each raster cell's centre)
// covers cells that the LiDAR's columns, cast from the poses the robot
// really stops at, pass between; once no viewpoint adds a cell, the oracle
// looks at what is left from view points of its own map. Without those
// looks its tour ended at 98.1 % and the run stuck. (Since viewpoints are
// taken within 0.15 m the tour alone finishes here; the looks are tested
// with viewpoints counted reached within navigation's 0.5 m, as before.)
TEST(Oracle, LooksAtWhatItsViewpointsMissedUntilItFinishes) {
  const World w = test::soak_world(9);
  RunConfig config;
  config.sim.max_time_s = 1200;
  config.options<OracleOptions>("oracle").viewpoint_tolerance_m = config.navigation.goal_tolerance_m;
  RunResult r = run_exploration(w, config, "oracle", 9);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete) << status_name(r.summary.status);
  EXPECT_GE(r.summary.completion, 0.99);

  config.options<OracleOptions>("oracle").max_close_looks = 0;
  config.sim.stuck_timeout_s = 60;  // it would wait there for good
  RunResult without = run_exploration(w, config, "oracle", 9);
  EXPECT_NE(without.summary.status, RunStatus::kComplete);
  EXPECT_LT(without.summary.completion, 0.99);
}

// A room seen only through a 0.5 m slit (the robot is 0.6 m wide). The
// cells at the edges of the view through it are seen from the viewpoints'
// own cells; counted reached within navigation's 0.5 m goal tolerance, the
// robot stopped where they were out of view and went on to other
// viewpoints for them: 24.6 m against 12.8 m. (The paper robot's hazards
// soak world 39, behind a 0.41 m slit, ended stuck at 98.6 % after 516 m;
// complete after 69 m with the viewpoints taken as poses.)
TEST(Oracle, TakesItsViewpointsAsPosesNotPlacesNearby) {
  const World w = room_behind_a_slit();
  RunConfig config;
  config.sim.max_time_s = 300;
  RunResult poses = run_exploration(w, config, "oracle", 1);
  EXPECT_EQ(poses.summary.status, RunStatus::kComplete) << status_name(poses.summary.status);
  config.options<OracleOptions>("oracle").viewpoint_tolerance_m = config.navigation.goal_tolerance_m;
  RunResult places = run_exploration(w, config, "oracle", 1);
  EXPECT_LT(poses.summary.distance_m, 0.75 * places.summary.distance_m);
}

// The maze of seed 55 as scripts/soak.sh makes it (36 x 21 m). TDLE's
// sweep keeps its frontier cells incrementally; when it was updated only in
// the cycles it swept, a corridor mapped while it waited never reached it,
// the sweep found nothing and TDLE declared done at 63.8 %, the corridor to
// a third of the maze in plain view.
TEST(Tdle, TheSweepSeesWhatWasMappedWhileItWaited) { expect_finishes_soak_world("tdle", 55); }

TEST(Tdle, RrtEdgeIsRejectedByObstaclesAndEndsAtUnknown) {
  // Row 0 at the top; cells of 0.1 m, so x = col * 0.1 + 0.05.
  OccupancyGrid g = test::grid_from_ascii({"..........",
                                           "....#.....",
                                           "......????",
                                           "......??#."});
  auto at = [](int col, int row_from_bottom) { return Vec2{col * 0.1 + 0.05, row_from_bottom * 0.1 + 0.05}; };
  EXPECT_EQ(tdle_edge(g, at(0, 3), at(9, 3)), 2);  // free all along the top row
  EXPECT_EQ(tdle_edge(g, at(0, 2), at(9, 2)), 0);  // through the wall cell
  EXPECT_EQ(tdle_edge(g, at(0, 1), at(9, 1)), 1);  // into the unknown: a frontier point
  EXPECT_EQ(tdle_edge(g, at(0, 0), at(9, 0)), 0);  // unknown, then an obstacle behind it
}

TEST(Tdle, RegionOrderStartsNearTheRobotAndKeepsThePreviousOrder) {
  TdleRegionOrderInput in;
  // Three regions in a row, 10 m apart; the robot at the left one.
  in.centres = {{5, 5}, {15, 5}, {25, 5}};
  in.indices = {{0, 0}, {1, 0}, {2, 0}};
  in.robot = {4, 5};
  std::vector<int> o = tdle_order(in, 7);
  EXPECT_EQ(o, (std::vector<int>{0, 1, 2}));
  // From the middle both ends are equally near; the previous order decides.
  in.robot = {15, 5};
  in.previous = {{1, 0}, {2, 0}, {0, 0}};
  o = tdle_order(in, 7);
  EXPECT_EQ(o, (std::vector<int>{1, 2, 0}));
  EXPECT_GT(tdle_order_score({1, 2, 0}, in), tdle_order_score({1, 0, 2}, in));
  // The exhaustive order is the best one by the score.
  double best = -1e18;
  std::vector<int> p{0, 1, 2};
  do {
    best = std::max(best, tdle_order_score(p, in));
  } while (std::next_permutation(p.begin(), p.end()));
  EXPECT_DOUBLE_EQ(tdle_order_score(o, in), best);
  // Seven or more: nearest neighbour by L1 from the robot.
  in.centres = {{0, 0}, {30, 0}, {10, 0}, {20, 0}, {40, 0}, {50, 0}, {60, 0}};
  in.indices.assign(7, {0, 0});
  in.robot = {1, 0};
  EXPECT_EQ(tdle_order(in, 7), (std::vector<int>{0, 2, 3, 1, 4, 5, 6}));
}

// A corridor 1 m wide in mapped rock, both ends unknown: 4 m of it known
// to the left of the robot, 12 m to the right. The goal at the left end is
// dropped by the filter once the robot sees 4 m further; the trees lag the
// map, and a target chosen at once lies at the right end, where a goal is
// kept until it too is seen (a TurtleBot3 in a maze shuttled between two
// corridors, each seen 3 m further per 16 m leg). The dropped goal's
// region, which still holds frontier cells, waits for its points.
TEST(Tdle, ADroppedGoalsRegionWaitsForTheTreesWhileItHoldsFrontierCells) {
  const auto next_goal_after_drop = [](double regrow_wait_s, Vec2* first, Vec2* next) {
    const int w = 240, left = 60, right = 239 - 20;  // the corridor's known cells: x in [left, right]
    std::vector<std::string> rows(80, std::string(w, '#'));
    for (int y = 35; y <= 44; ++y) {
      rows[y] = std::string(w, '#');
      for (int x = 0; x < w; ++x) rows[y][x] = x >= left && x <= right ? '.' : '?';
    }
    OccupancyGrid g = test::grid_from_ascii(rows);
    Costmap cm = test::bare_costmap(g);
    TdleOptions o;
    o.regrow_wait_s = regrow_wait_s;
    TdlePlanner p(o);
    const Pose2 robot{(left + 40) * 0.1, 4.0, kPi};
    double t = 0.0;
    PlannerDecision d;
    for (; t < 30.0 && d.kind != PlannerDecision::Kind::kGoal; t += 0.2) d = p.plan(test::whole_map_input(g, cm, robot, t));
    if (d.kind != PlannerDecision::Kind::kGoal) return false;
    *first = d.goal;
    // Two seconds on the way to it (the goal re-sent, not re-chosen) ...
    for (const double until = t + 2.0; t < until; t += 0.2) {
      PlannerInput in = test::whole_map_input(g, cm, robot, t);
      in.navigating = true;
      if (p.plan(in).kind != PlannerDecision::Kind::kKeep) return false;
    }
    // ... then the robot sees 4 m further left.
    for (int x = left - 40; x < left; ++x) {
      for (int y = 35; y <= 44; ++y) g.data()[g.index({x, y})] = -3.0f;
    }
    cm = test::bare_costmap(g);
    for (d = {}; t < 60.0 && d.kind != PlannerDecision::Kind::kGoal; t += 0.2) {
      PlannerInput in = test::whole_map_input(g, cm, robot, t);
      in.navigating = true;
      d = p.plan(in);
    }
    if (d.kind != PlannerDecision::Kind::kGoal) return false;
    *next = d.goal;
    return true;
  };
  Vec2 first, next;
  ASSERT_TRUE(next_goal_after_drop(TdleOptions{}.regrow_wait_s, &first, &next));
  ASSERT_LT(first.x, 6.5) << "the first goal is not the left end: the test compares nothing";
  EXPECT_LT(next.x, 4.0) << "the next goal left the region: (" << next.x << ", " << next.y << ")";
  // Without the wait the next goal is the right end.
  ASSERT_TRUE(next_goal_after_drop(0.0, &first, &next));
  ASSERT_LT(first.x, 6.5);
  EXPECT_GT(next.x, 17.0);
}

TEST(Tdle, ExploresASmallScene) { expect_explores("tdle"); }

// A closed 4.8 m x 2 m room, free, with four 3 x 3 unknown pockets 1 m
// apart: frontier cells for the sweep, too small for the trees' filter.
OccupancyGrid room_with_pockets() {
  std::vector<std::string> rows(20, std::string(48, '.'));
  for (int x = 0; x < 48; ++x) rows[0][x] = rows[19][x] = '#';
  for (int y = 0; y < 20; ++y) rows[y][0] = rows[y][47] = '#';
  for (int k = 0; k < 4; ++k) {
    for (int y = 9; y < 12; ++y) {
      for (int x = 6 + 10 * k; x < 9 + 10 * k; ++x) rows[y][x] = '?';
    }
  }
  return test::grid_from_ascii(rows);
}

TEST(Tdle, ASweptCellIsTriedOnceAndAFailedTryIsNoStrike) {
  // The trees find nothing to keep; after idle_done_s the sweep looks at
  // the pockets, nearest by path first. A look navigation could not take
  // (no view point) is no strike: all four are tried, one right after
  // the other, though max_sweep_strikes is 3. A look reached is taken
  // (the point is kept until the report comes) and never named again.
  OccupancyGrid g = room_with_pockets();
  Costmap cm = test::bare_costmap(g);
  TdleOptions o;
  TdlePlanner p(o);
  const Pose2 robot{0.5, 1.0, 0.0};
  double t = 0.0;
  PlannerDecision d;
  for (; t < o.idle_done_s + 1.0; t += 0.1) {
    d = p.plan(test::whole_map_input(g, cm, robot, t));
    if (d.kind != PlannerDecision::Kind::kKeep) break;
  }
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GE(t, o.idle_done_s - 1e-9);
  EXPECT_TRUE(d.look);
  std::vector<Vec2> tried{d.goal};
  EXPECT_LT(d.goal.x, 1.0);  // the pocket nearest the robot
  // Five seconds without a report: the look stands.
  for (int k = 0; k < 50; ++k) {
    PlannerInput pursuing = test::whole_map_input(g, cm, robot, t += 0.1);
    pursuing.navigating = true;
    EXPECT_EQ(p.plan(pursuing).kind, PlannerDecision::Kind::kKeep);
  }
  // Reached, nothing mapped (a strike); then three looks without a view point.
  PlannerInput in = test::whole_map_input(g, cm, robot, t += 0.1);
  in.events = {{NavEvent::Kind::kReached, d.goal, d.goal_id}};
  for (int look = 1; look < 4; ++look) {
    d = p.plan(in);
    ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal) << "look " << look << " at t " << t;
    EXPECT_TRUE(d.look);
    for (const Vec2& q : tried) EXPECT_GT(distance(d.goal, q), o.blacklist_radius_m) << look;
    tried.push_back(d.goal);
    in = test::whole_map_input(g, cm, robot, t += 0.1);
    in.events = {{NavEvent::Kind::kUnreachable, d.goal, d.goal_id}};
  }
  // All four tried: done.
  EXPECT_EQ(p.plan(in).kind, PlannerDecision::Kind::kDone);
}

TEST(Tdle, APointBehindASlitIsNoGoalButIsLookedAt) {
  // The robot's room (left) is closed but for a slit 0.4 m wide in the
  // wall at x = 2 m; behind it a free strip, then the unknown. The trees
  // pass the slit (their edge test is the map's) and find frontier points
  // behind it; no path reaches them (the robot is 0.7 m wide), so none is
  // sent as a goal: after idle_done_s the sweep looks at the unknown
  // through the slit.
  std::vector<std::string> rows(20, std::string(40, '.'));
  for (int x = 0; x < 40; ++x) rows[0][x] = rows[19][x] = '#';
  for (int y = 0; y < 20; ++y) {
    rows[y][0] = '#';
    if (y < 8 || y > 11) rows[y][20] = '#';
    for (int x = 29; x < 39; ++x) rows[y][x] = '?';
    rows[y][39] = '#';  // the far wall, seen through the slit: the unknown lies inside the known box
  }
  OccupancyGrid g = test::grid_from_ascii(rows);
  const Costmap cm = test::costmap(g, 0.35, 0.36);
  TdleOptions o;
  TdlePlanner p(o);
  const Pose2 robot{1.0, 1.0, 0.0};
  PlannerDecision d;
  double t = 0.0;
  for (; t < o.idle_done_s + 1.0; t += 0.1) {
    d = p.plan(test::whole_map_input(g, cm, robot, t));
    if (d.kind == PlannerDecision::Kind::kGoal) break;
  }
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_TRUE(d.look) << "a go goal at (" << d.goal.x << ", " << d.goal.y << ") t " << t;
  EXPECT_GT(d.goal.x, 2.0);
}

TEST(Coverage, RandomisedCoverPicksAmongTheTopKAndIsSeeded) {
  // Five sets of equal gain: top_k = 3 picks among the first three only.
  std::vector<std::vector<int>> sets = {{0}, {1}, {2}, {3}, {4}};
  std::mt19937_64 a(7), b(7);
  std::vector<int> ca = greedy_cover(sets, 5, 1, 0.2, 3, &a);
  std::vector<int> cb = greedy_cover(sets, 5, 1, 0.2, 3, &b);
  ASSERT_EQ(ca.size(), 1u);
  EXPECT_LT(ca[0], 3);
  EXPECT_EQ(ca, cb);  // the same seed, the same cover
}

TEST(Tare, ExploresASmallScene) { expect_explores("tare"); }

// The maze of seed 148 as scripts/soak.sh makes it (36 x 33 m). A corridor
// at the edge of a global subspace whose centre lay inside the local
// horizon while the corridor lay outside it: the global tour skipped the
// subspace, the local level did not hold the corridor's targets, and TARE
// declared the maze done at 57.4 %.
TEST(Tare, TargetsOutsideTheHorizonStayInTheGlobalTour) { expect_finishes_soak_world("tare", 148); }

// The hazards world of seed 108 (22 x 22 m): a room seen only through a
// slit narrower than the robot. Its frontier lies past cells no ray has
// crossed yet; when unknown cells blocked a viewpoint's line of sight, no
// viewpoint covered that frontier, it was given up and TARE ended at
// 95.6 %. Unknown cells do not occlude now, as in TARE.
TEST(Tare, AViewpointSeesThroughASlitAcrossUnknownCells) { expect_finishes_soak_world("tare", 108); }

// The hazards world of seed 36 (33 x 21 m): the room behind the slit is
// left for the looks before done. When every stray frontier cell was a
// look, the unmapped corner of a low box beside the robot came first; three
// such looks mapped next to nothing, the strikes ended the looks, and TARE
// declared done at 95.3 % with the room's fan edges open. The looks go to
// frontier groups of five cells now.
TEST(Tare, TheLooksBeforeDoneReachTheRoomBehindASlit) { expect_finishes_soak_world("tare", 36); }

}  // namespace
}  // namespace hphs
