#include "planner/hphs/hphs_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "app/runner.h"
#include "planner/common/frontier_cells.h"
#include "planner/hphs/sampling.h"
#include "test_util.h"

namespace hphs {
namespace {

LidarSamplingOptions lidar_options() { return LidarSamplingOptions{}; }

double bin_angle_deg(double bin) { return -180.0 + bin; }  // 360 bins of 1 degree, wrapping

TEST(LidarSampling, RangeJumpGivesAGapFrontierBetweenTheReturns) {
  std::vector<double> r(360, 3.0);
  for (int i = 200; i < 360; ++i) r[i] = 5.0;  // a 2 m jump between bins 199 and 200 ...
  std::vector<FrontierPoint> f = sample_binned(r, {0, 0, 0}, lidar_options());
  ASSERT_EQ(f.size(), 2u);  // ... and one across the wrap, between bins 359 and 0
  EXPECT_EQ(f[0].kind, FrontierKind::kGap);
  double a = deg_to_rad(bin_angle_deg(199.5));
  EXPECT_NEAR(f[0].p.x, 4.0 * std::cos(a), 1e-9);
  EXPECT_NEAR(f[0].p.y, 4.0 * std::sin(a), 1e-9);
  a = deg_to_rad(bin_angle_deg(359.5));
  EXPECT_NEAR(f[1].p.x, 4.0 * std::cos(a), 1e-9);
  EXPECT_NEAR(f[1].p.y, 4.0 * std::sin(a), 1e-9);
  // Below r_gap (1.2 m): nothing.
  for (int i = 200; i < 360; ++i) r[i] = 4.0;
  EXPECT_TRUE(sample_binned(r, {0, 0, 0}, lidar_options()).empty());
}

TEST(LidarSampling, AWallSeenAtAGrazingAngleGivesNoGapFrontier) {
  // A straight wall 0.5 m to the robot's left: towards its far end the
  // 1-degree bins meet it metres apart, jumps above r_gap that hide
  // nothing. Behind the robot, a 3 m circle.
  std::vector<double> r(360, 3.0);
  for (int i = 181; i < 360; ++i) {
    double range = 0.5 / std::sin(deg_to_rad(bin_angle_deg(i)));
    r[i] = std::min(range, 10.0);
  }
  auto on_wall = [](const std::vector<FrontierPoint>& f) {
    int n = 0;
    for (const auto& p : f) n += p.kind == FrontierKind::kGap && std::fabs(p.p.y - 0.5) < 0.3;
    return n;
  };
  LidarSamplingOptions o = lidar_options();
  EXPECT_EQ(on_wall(sample_binned(r, {0, 0, 0}, o)), 0);
  o.surface_tolerance_m = 0.0;  // the published code: every jump counts
  EXPECT_GE(on_wall(sample_binned(r, {0, 0, 0}, o)), 2);
  // The wall's open ends (into empty bins) and the circle's edges still
  // give gap frontiers: they do hide something.
  EXPECT_GE(sample_binned(r, {0, 0, 0}, lidar_options()).size(), 1u);
}

TEST(LidarSampling, EmptySectorGivesAnOpenSectorFrontierOnItsMiddleAngle) {
  LidarSamplingOptions o = lidar_options();
  std::vector<double> r(360, 3.0);
  for (int i = 170; i < 190; ++i) r[i] = o.max_range_m;  // 20 deg without returns, ahead
  std::vector<FrontierPoint> f = sample_binned(r, {1.0, 2.0, kPi / 2}, o);
  std::vector<FrontierPoint> open;
  for (const auto& p : f) {
    if (p.kind == FrontierKind::kOpenSector) open.push_back(p);
  }
  ASSERT_EQ(open.size(), 1u);
  double a = kPi / 2 + deg_to_rad(bin_angle_deg(179.5));
  EXPECT_NEAR(open[0].p.x, 1.0 + 10.0 * std::cos(a), 1e-9);
  EXPECT_NEAR(open[0].p.y, 2.0 + 10.0 * std::sin(a), 1e-9);
  // A 10 deg sector is below theta_inf (15 deg): no open-sector frontier.
  std::fill(r.begin(), r.end(), 3.0);
  for (int i = 170; i < 180; ++i) r[i] = o.max_range_m;
  for (const auto& p : sample_binned(r, {0, 0, 0}, o)) EXPECT_NE(p.kind, FrontierKind::kOpenSector);
}

TEST(LidarSampling, AClosedCircleFillsEveryBinAndGivesNoFrontier) {
  // A 3 m circle around the sensor, seen by one level beam over azimuths
  // -180..179 deg: every bin holds 3 m, the one at 179.5 deg included.
  Scan scan;
  scan.pose = {0, 0, 0};
  scan.elevation_rad = {0.0f};
  for (int k = 0; k < 360; ++k) {
    scan.azimuth_rad.push_back(static_cast<float>(deg_to_rad(-180.0 + k)));
    scan.range_m.push_back(3.0f);
  }
  scan.band_range_m = scan.range_m;
  std::vector<double> r = bin_slice(scan, lidar_options());
  ASSERT_EQ(r.size(), 360u);
  for (double v : r) EXPECT_NEAR(v, 3.0, 1e-6);
  EXPECT_TRUE(sample_lidar_frontiers(scan, lidar_options()).empty());
}

// The image sampling grows obstacles by stamping OpenCV's own thick lines
// instead of drawing each contour step through cv::drawContours; the
// frontier points must be those of the published pipeline, drawn by
// OpenCV, on maps with obstacles everywhere, along the window's edges too.
TEST(ImageSampling, StampedObstacleGrowthGivesOpenCVsPoints) {
  std::mt19937 rng(3);
  int points = 0;
  for (int trial = 0; trial < 40; ++trial) {
    OccupancyGrid map(0.1);
    map.ensure_contains({0, 0}, {119, 89}, 0);
    const int w = map.width(), h = map.height();
    // The known part: 80 x 60 cells somewhere in the window, on its edge
    // in some trials.
    const int ox = (trial * 7) % 41, oy = (trial * 11) % 31;
    std::uniform_int_distribution<int> cx(ox, ox + 79), cy(oy, oy + 59), len(1, 12);
    for (int i = 0; i < w * h; ++i) map.data()[i] = 0.0f;  // unknown
    for (int k = 0; k < 6; ++k) {  // free rooms
      const int x = cx(rng), y = cy(rng), a = 3 * len(rng), b = 3 * len(rng);
      for (int yy = y; yy < std::min(oy + 60, y + b); ++yy)
        for (int xx = x; xx < std::min(ox + 80, x + a); ++xx) map.data()[yy * w + xx] = -3.0f;
    }
    for (int k = 0; k < 25; ++k) {  // obstacles, some on the edges
      const int x = k < 4 ? ox + (k % 2) * 79 : cx(rng), y = cy(rng), a = len(rng), b = len(rng);
      for (int yy = y; yy < std::min(oy + 60, y + b); ++yy)
        for (int xx = x; xx < std::min(ox + 80, x + a); ++xx) map.data()[yy * w + xx] = 3.0f;
    }
    ImageSamplingOptions o;
    o.obstacle_grow_px = 1 + trial % 7;
    const std::vector<FrontierPoint> got = sample_image_frontiers(map, {6.0, 4.5}, 50.0, o);
    // The published pipeline.
    cv::Mat img(h, w, CV_8UC1), obstacles(h, w, CV_8UC1, cv::Scalar(0));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const CellState st = map.state_at(y * w + x);
        img.at<uchar>(y, x) = st == CellState::kOccupied ? 0 : (st == CellState::kFree ? 255 : 205);
        obstacles.at<uchar>(y, x) = st == CellState::kOccupied ? 255 : 0;
      }
    }
    cv::Mat edges;
    cv::Canny(img, edges, 50, 150);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(obstacles, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    cv::drawContours(edges, contours, -1, cv::Scalar(0), o.obstacle_grow_px);
    contours.clear();
    cv::findContours(edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    ASSERT_EQ(got.size(), contours.size()) << "trial " << trial;
    for (size_t i = 0; i < contours.size(); ++i) {
      const cv::Moments m = cv::moments(contours[i]);
      if (std::fabs(m.m00) > 1e-9) {
        EXPECT_DOUBLE_EQ(got[i].p.x, (m.m10 / m.m00 + 0.5) * 0.1) << "trial " << trial;
        EXPECT_DOUBLE_EQ(got[i].p.y, (m.m01 / m.m00 + 0.5) * 0.1) << "trial " << trial;
      }
    }
    points += static_cast<int>(got.size());
    // Drawn over the known cells' box only (what HPHS passes): the same
    // points, to the bit.
    CellIndex lo, hi;
    ASSERT_TRUE(map.known_bounds(&lo, &hi));
    const CellBox known{lo, hi};
    const std::vector<FrontierPoint> cropped = sample_image_frontiers(map, {4.0, 3.0}, 50.0, o, &known);
    ASSERT_EQ(cropped.size(), got.size()) << "trial " << trial;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(cropped[i].p.x, got[i].p.x) << "trial " << trial;
      EXPECT_EQ(cropped[i].p.y, got[i].p.y) << "trial " << trial;
    }
  }
  EXPECT_GT(points, 200);
}

TEST(Dtw, IdenticalSequencesAreZeroAndShiftsCost) {
  std::vector<Vec2> a = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  EXPECT_DOUBLE_EQ(dtw(a, a), 0.0);
  std::vector<Vec2> b = a, c = a;
  for (auto& p : b) p.y += 0.5;
  for (auto& p : c) p.y += 2.0;
  EXPECT_GT(dtw(a, b), 0.0);
  EXPECT_GT(dtw(a, c), dtw(a, b));
  EXPECT_DOUBLE_EQ(dtw(a, b), 4 * 0.5);
}

TEST(Arrangement, BestOrderIsTheBruteForceMaximumOfEq3) {
  std::vector<Vec2> centres = {{5, 0}, {-3, 4}, {10, 10}, {0, -6}, {-8, -2}};
  std::vector<Vec2> previous = {{-3, 4}, {5, 0}, {10, 10}};
  ArrangementOptions o;
  Vec2 robot{1, 1};
  std::vector<int> got = arrange(centres, robot, previous, o);
  std::vector<int> perm = {0, 1, 2, 3, 4};
  double best = -1;
  std::vector<int> best_perm;
  do {
    std::vector<Vec2> order;
    for (int i : perm) order.push_back(centres[i]);
    double rev = revenue(order, robot, previous, o);
    if (rev > best) {
      best = rev;
      best_perm = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_EQ(got, best_perm);
  // Without a previous order, Eq. 4's lambda3 makes the first leg
  // dominant: the order starts at the subregion nearest the robot.
  EXPECT_EQ(arrange(centres, robot, {}, o)[0], 0);
}

TEST(Arrangement, TourVariantWeighsTheTripBackThatEq3Discounts) {
  // One subregion 3 m behind the robot, four in a row ahead from 1 m.
  // Eq. 3 (lambda3 = 3 on the first leg) starts ahead and leaves the one
  // behind for last (a 7 m trip back); the open tour goes behind first
  // (10 m in all against 11 m).
  const std::vector<Vec2> centres = {{-3, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  ArrangementOptions o;
  o.lambda2 = 0.0;
  std::vector<int> eq3 = arrange(centres, {0, 0}, {}, o);
  EXPECT_EQ(eq3.front(), 1);
  EXPECT_EQ(eq3.back(), 0);
  o.tour = true;
  EXPECT_EQ(arrange(centres, {0, 0}, {}, o), (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(Selection, PrefersNearPointsAheadAndUnknownSurroundings) {
  OccupancyGrid g = test::grid_from_ascii(std::vector<std::string>(100, std::string(100, '.')));
  HphsPlanner p{HphsOptions{}};
  Pose2 pose{5.0, 5.0, 0.0};
  // Same surroundings: at equal distance the point ahead wins; ahead, the
  // nearer one wins.
  std::vector<Vec2> cand = {{5.0 - 3.0, 5.0}, {5.0 + 3.0, 5.0}};
  EXPECT_EQ(p.select(cand, g, pose), 1);
  std::vector<Vec2> ahead = {{9.0, 5.0}, {6.5, 5.0}};
  EXPECT_EQ(p.select(ahead, g, pose), 1);
  // Information gain decides between equally far points (tau3 vs nothing else).
  OccupancyGrid h = g;
  for (int y = 60; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) h.data()[h.index({x, y})] = 0.0f;  // unknown above y = 6 m
  }
  std::vector<Vec2> two = {{7.0, 3.0}, {7.0, 7.0}};  // symmetric about the heading
  EXPECT_EQ(p.select(two, h, pose), 1);
}

TEST(Filter, ValidityWindowRejectsKnownAndObstructedPoints) {
  OccupancyGrid g = test::grid_from_ascii({
      "????????????????????",
      "????????????????????",
      "????????????????????",
      "????????????????????",
      "????????????????????",
      "....................",
      "....................",
      "....................",
      "....................",
      "....................",
      "....................",
      "....................",
      "....................",
      "..........#.........",
  });
  HphsPlanner p{HphsOptions{}};
  EXPECT_TRUE(p.valid_on_map(g, {0.55, 0.95}));    // on the free/unknown border
  EXPECT_FALSE(p.valid_on_map(g, {0.55, 0.45}));   // all known
  EXPECT_FALSE(p.valid_on_map(g, {0.55, 1.35}));   // all unknown
  EXPECT_FALSE(p.valid_on_map(g, {1.05, 0.05}));   // on an obstacle
}

// HPHS with only its termination searches looking (no sampling, no looks).
HphsOptions termination_only() {
  HphsOptions o;
  o.lidar_sampling = false;
  o.image_sampling = false;
  o.look_at_unreachable = false;
  return o;
}

// The far end of a corridor seen only at the range cap: its edge cells are
// sparse (the 1 deg columns lie 17 cm apart at 10 m), as the end of a maze
// corridor mapped from 10 m away was (generated maze 151). The dense check
// must group them into one frontier: grouped within 2 cells they fall into
// groups of 9 and 5, both under the 10 cells a group needs, and the
// exploration was declared done at 88 %.
TEST(Termination, AnEdgeSeenAtTheRangeCapIsOneFrontierGroup) {
  std::vector<std::string> rows;
  const std::string interior_unknown(30, '?');
  for (int y = 0; y < 5; ++y) rows.push_back("##" + interior_unknown + "##");
  // The edge as the map held it (row by row from the unknown side).
  rows.push_back("##" + std::string("???..?????????????????????????") + "##");
  rows.push_back("##" + std::string("??...?.?....?.?.??????????????") + "##");
  rows.push_back("##" + std::string("??.................?..?.??????") + "##");
  rows.push_back("##" + std::string("??..........................??") + "##");
  for (int y = 0; y < 20; ++y) rows.push_back("##" + std::string(30, '.') + "##");
  rows.push_back(std::string(34, '#'));
  const OccupancyGrid g = test::grid_from_ascii(rows);
  const Costmap cm = test::costmap(g, 0.35, 0.8);
  auto verdict = [&](int group_radius) {
    HphsOptions o = termination_only();
    o.dense_group_radius_cells = group_radius;
    o.dense_check_open_edges = false;  // the grouping alone
    HphsPlanner p{o};
    return test::decide(&p, g, cm, {1.7, 0.5, kPi / 2}, o.done_confirm_cycles + 1);
  };
  const PlannerDecision joined = verdict(3);
  ASSERT_EQ(joined.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GT(joined.goal.y, 2.0);  // on the edge, 2.1 to 2.5 m up (the free rows end at 2.0 m)
  EXPECT_EQ(verdict(2).kind, PlannerDecision::Kind::kDone);
}

// The far side of a 1 m door as a TurtleBot3 Burger mapped it
// (test::door_patch(110)): its edge's pieces hold 4 to 6 dense cells, under the
// 7 a group needs. HPHS declared generated rooms world 110 done at 4.3 %.

// The same patch with the unknown beyond its edge walled in two cells out:
// the same dense cells, now bordering a pocket the map encloses.
std::vector<std::string> door_pocket() {
  std::vector<std::string> rows = test::door_patch(110);
  const std::vector<std::string> patch = rows;
  for (int y = 0; y <= 21; ++y) {
    for (int x = 0; x < static_cast<int>(rows[y].size()); ++x) {
      if (patch[y][x] != '?') continue;
      bool near = false;
      for (int dy = -2; dy <= 2 && y < 20; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const int yy = y + dy, xx = x + dx;
          near = near || (yy >= 0 && yy < 20 && xx >= 0 && xx < static_cast<int>(patch[yy].size()) &&
                          patch[yy][xx] == '.');
        }
      }
      if (!near) rows[y][x] = '#';
    }
  }
  return rows;
}

PlannerDecision dense_verdict(const OccupancyGrid& g, bool open_edges) {
  const Costmap cm = test::costmap(g, 0.15, 0.3);
  HphsOptions o = termination_only();
  o.dense_check_min_cells = 7;  // the Burger's (max(7, E / 1 m))
  o.dense_check_open_edges = open_edges;
  HphsPlanner p{o};
  return test::decide(&p, g, cm, {2.75, 1.5, kPi / 2}, o.done_confirm_cycles + 1);
}

TEST(Termination, ADoorsFarSideSeenAtTheRangeCapKeepsTheExplorationGoing) {
  const OccupancyGrid g = test::grid_from_ascii(test::door_patch(110));
  const PlannerDecision d = dense_verdict(g, /*open_edges=*/true);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GT(d.goal.y, 3.1);  // past the door (the room's wall is at 3.0 to 3.1 m)
  EXPECT_EQ(dense_verdict(g, /*open_edges=*/false).kind, PlannerDecision::Kind::kDone);
}

TEST(Termination, APocketTheMapEnclosesIsNoOpenEdge) {
  const OccupancyGrid open = test::grid_from_ascii(test::door_patch(110));
  const OccupancyGrid pocket = test::grid_from_ascii(door_pocket());
  auto dense_cells = [](const OccupancyGrid& g) {
    std::vector<uint8_t> flags(static_cast<size_t>(g.width()) * g.height(), 0);
    detect_frontier_cells(g, {0, 0}, {g.width() - 1, g.height() - 1}, FrontierCellOptions{}, &flags);
    return std::count(flags.begin(), flags.end(), 1);
  };
  ASSERT_EQ(dense_cells(pocket), dense_cells(open));  // the walls stand clear of the edge
  EXPECT_EQ(dense_verdict(pocket, /*open_edges=*/true).kind, PlannerDecision::Kind::kDone);
}

// A room (0.1 m cells) with what its east wall shows a TurtleBot3 Burger
// (lethal radius 0.155 m): `opening` is "corridor" (a corridor 0.4 m wide
// whose mapped end, 1 m out, is a frontier 4 cells across, as on
// generated hazards world 135) or "slit" (a gap of 2 cells with the
// unknown beyond, narrower than the robot can pass).
std::vector<std::string> burger_room(const std::string& opening) {
  std::vector<std::string> rows(22, std::string(40, '?'));
  auto at = [&](int x, int y) -> char& { return rows[21 - y][x]; };  // y up
  for (int y = 0; y <= 21; ++y) {
    for (int x = 0; x <= 21; ++x) at(x, y) = (x == 0 || x == 21 || y == 0 || y == 21) ? '#' : '.';
  }
  if (opening == "corridor") {
    for (int x = 21; x <= 30; ++x) {
      at(x, 8) = at(x, 13) = '#';
      for (int y = 9; y <= 12; ++y) at(x, y) = '.';
    }
  } else {
    at(21, 10) = at(21, 11) = '?';
  }
  return rows;
}

PlannerDecision passage_verdict(const std::string& opening, int passage_cells) {
  const OccupancyGrid g = test::grid_from_ascii(burger_room(opening));
  const Costmap cm = test::costmap(g, 0.155, 0.3);
  HphsOptions o = termination_only();
  o.dense_check_min_cells = 7;            // the Burger's (max(7, E / 1 m))
  o.dense_passage_min_cells = passage_cells;  // the Burger's is 2 (floor(lethal / cell) + 1)
  HphsPlanner p{o};
  return test::decide(&p, g, cm, {1.0, 1.0, 0.0}, o.done_confirm_cycles + 1);
}

TEST(Termination, ACorridorsMappedEndKeepsTheExplorationGoing) {
  const PlannerDecision d = passage_verdict("corridor", 2);
  ASSERT_EQ(d.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GT(d.goal.x, 3.0);  // at the corridor's end (its free cells end at 3.1 m)
  EXPECT_NEAR(d.goal.y, 1.1, 0.25);
  // Without the passage rule the 4 cells are under the group minimum, and
  // the exploration ends with the corridor unseen.
  EXPECT_EQ(passage_verdict("corridor", 0).kind, PlannerDecision::Kind::kDone);
}

TEST(Termination, ASlitTheRobotCannotPassIsNoPassage) {
  EXPECT_EQ(passage_verdict("slit", 2).kind, PlannerDecision::Kind::kDone);  // the cells beside it are lethal
}

// A sliver of unknown cells along a wall, 1.2 m long and two cells deep,
// that no path reaches (the cells between a fountain and the wall behind
// it, indoor 2): its frontier cells are one dense group. Once navigation
// reports the termination search's find there unreachable, the rest of
// the sliver is the same place; with revisit_failed_searches it is given
// up and the exploration ends, without it the searches offer the next
// cell 0.5 m along, and the robot drove back across the map for each.
PlannerDecision after_failed_search(bool revisit_failed) {
  std::vector<std::string> rows;
  rows.push_back(std::string(40, '#'));
  rows.push_back("#" + std::string(14, '.') + std::string(12, '?') + std::string(13, '.') + "#");
  rows.push_back("#" + std::string(14, '.') + std::string(12, '?') + std::string(13, '.') + "#");
  for (int y = 0; y < 25; ++y) rows.push_back("#" + std::string(38, '.') + "#");
  rows.push_back(std::string(40, '#'));
  const OccupancyGrid g = test::grid_from_ascii(rows);
  const Costmap cm = test::costmap(g, 0.35, 0.8);
  HphsOptions o = termination_only();
  o.revisit_failed_searches = revisit_failed;
  HphsPlanner p{o};
  const Pose2 pose{2.0, 0.5, kPi / 2};
  const PlannerDecision first = test::decide(&p, g, cm, pose, o.done_confirm_cycles + 1);
  EXPECT_EQ(first.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GT(first.goal.y, 2.4);  // at the sliver (its free side ends at 2.6 m)
  PlannerDecision d = first;
  for (int k = 0; k < 2 * o.done_confirm_cycles + 2; ++k) {
    PlannerInput in = test::whole_map_input(g, cm, pose, 2.0 + 0.1 * k);
    if (k == 0) in.events.push_back({NavEvent::Kind::kUnreachable, first.goal, first.goal_id});
    d = p.plan(in);
    if (d.kind != PlannerDecision::Kind::kKeep) break;
  }
  return d;
}

TEST(Termination, ASliverNoPathReachesIsGivenUpAsOnePlace) {
  EXPECT_EQ(after_failed_search(/*revisit_failed=*/true).kind, PlannerDecision::Kind::kDone);
  const PlannerDecision again = after_failed_search(/*revisit_failed=*/false);
  ASSERT_EQ(again.kind, PlannerDecision::Kind::kGoal);
  EXPECT_GT(again.goal.y, 2.4);  // another cell of the same sliver
}

// A room whose north wall shows a 2 m hole with unknown beyond (`open`), or
// is whole (`closed`). HPHS's termination search sends the robot to the
// hole; the wall closes while it goes; then the hole opens again (a wall
// that steep rays mark and grazing rays from afar clear). With the robot
// near the hole when it closed, the place was seen to: the exploration ends
// instead of sending the robot back (a TurtleBot3 Burger shuttled 950 m
// between such places after 99 % on indoor 2). With the robot still far
// off, the hole is sought again: marking it would hide what lies around it
// (generated rooms world 140 ended at 80.2 %, the TurtleBot2's maze world
// 148 at 58.0 %).
TEST(Termination, AFrontierThatClosedWithTheRobotNearIsNotSoughtAgain) {
  auto room = [](bool open) {
    std::vector<std::string> rows(3, std::string(40, '?'));
    rows.push_back(std::string(10, '#') + std::string(20, open ? '.' : '#') + std::string(10, '#'));
    for (int y = 0; y < 29; ++y) rows.push_back("#" + std::string(38, '.') + "#");
    rows.push_back(std::string(40, '#'));
    return test::grid_from_ascii(rows);
  };
  const OccupancyGrid open = room(true), closed = room(false);
  const Costmap cm_open = test::costmap(open, 0.35, 0.8), cm_closed = test::costmap(closed, 0.35, 0.8);
  for (bool near : {false, true}) {
    HphsOptions o = termination_only();
    o.visited_goal_radius_m = 0.8;  // near: within 1.6 m of the hole
    o.min_sample_distance_m = 1.0;  // a hole 1.5 m off is still a frontier
    HphsPlanner p{o};
    const Pose2 pose{2.0, near ? 1.6 : 1.0, kPi / 2};
    const PlannerDecision first = test::decide(&p, open, cm_open, pose, o.done_confirm_cycles + 1);
    ASSERT_EQ(first.kind, PlannerDecision::Kind::kGoal) << near;
    EXPECT_GT(first.goal.y, 2.9) << near;  // at the hole (the wall's row is 2.9 to 3.0 m)
    double t = 2.0;
    for (int k = 0; k < 2; ++k) {  // the wall closes on the way: the goal settles
      PlannerInput in = test::whole_map_input(closed, cm_closed, pose, t);
      in.navigating = true;
      t += 0.1;
      if (p.plan(in).kind != PlannerDecision::Kind::kKeep) break;
    }
    // Navigation gave up on the settled goal; the hole opens again.
    const PlannerDecision again = test::decide(&p, open, cm_open, pose, o.done_confirm_cycles + 1);
    if (near) {
      EXPECT_EQ(again.kind, PlannerDecision::Kind::kDone) << again.goal.x << " " << again.goal.y;
    } else {
      ASSERT_EQ(again.kind, PlannerDecision::Kind::kGoal);
      EXPECT_GT(again.goal.y, 2.9);
    }
  }
}

// A small scene: two rooms joined by a door, explored with every ablation.
World two_rooms() {
  World w = test::square_room(4.0);
  w.name = "two_rooms";
  w.start = {-2.0, 0.0, 0.0};
  w.primitives.push_back(test::box(-0.1, -4.0, 0.1, -0.6));
  w.primitives.push_back(test::box(-0.1, 0.6, 0.1, 4.0));
  return w;
}

class Ablation : public ::testing::TestWithParam<int> {};

TEST_P(Ablation, StillExploresToCompletion) {
  RunConfig c;
  c.sim.max_time_s = 300;
  switch (GetParam()) {
    case 1: c.options<HphsOptions>("hphs").lidar_sampling = false; break;
    case 2: c.options<HphsOptions>("hphs").image_sampling = false; break;
    case 3: c.options<HphsOptions>("hphs").subregions = false; break;
    case 4: c.options<HphsOptions>("hphs").arrangement.lambda2 = 0.0; break;
    default: break;
  }
  RunResult r = run_exploration(two_rooms(), c, "hphs", 1);
  EXPECT_EQ(r.summary.status, RunStatus::kComplete);
  // Without LiDAR sampling a few corners stay unseen (0.949 measured).
  EXPECT_GE(r.summary.completion, 0.93);
}

INSTANTIATE_TEST_SUITE_P(Hphs, Ablation, ::testing::Values(0, 1, 2, 3, 4));

}  // namespace
}  // namespace hphs
