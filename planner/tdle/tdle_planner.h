// TDLE (Zhao et al., CASE 2023) in 2-D: RRT frontier detection, a 3 x 3
// regional division ordered by permutation with DTW, and a target chosen
// inside the first region (facts in ../shared/paper/baselines.md).
//
// Detection: a global tree rooted at the start that keeps growing over the
// known map's bounding box, and a local tree rooted at the robot, reset
// after each frontier it finds; iterations_per_s per tree of simulated
// time, stride_m per step. An edge is walked cell by cell: an occupied cell
// rejects it, an unknown cell makes its end a frontier point, otherwise
// the end joins the tree.
// Filter: a point is added only if none lies within min_spacing_m; at most
// max_points (the oldest dropped); points on inflated cost or with fewer
// than min_unknown_samples unknown cells among info_samples^2 samples
// spaced info_spacing_cells apart are removed each cycle.
// Regions: a fixed 3 x 3 grid over the known map's bounding box; a region
// takes part with at least region_min_points points or a mostly unknown
// area. With fewer than 7 regions every order is scored,
//   7 exp(-DTW(order, previous) / (n + m)) - L / (n + 1) - 2 |robot - c_0|_1,
// L the sum of squared index distances between consecutive regions (DTW
// over region indices); with 7 or more, nearest neighbour by L1 distance
// (the published code's annealing branch never runs).
// Target: among the points of the first region that has points, the
// maximum of 0.5 z(G) + 0.5 z(IG) - M, z a standard score, G minus the
// distance to the next region's centre, IG the points within +-1 m,
// M = exp(2 (2 |bearing| / pi - 1)). The goal is re-sent every 0.7 s: it is
// kept while it is still a frontier point, and a new target is chosen when
// it is reached, found unreachable or dropped by the filter (our reading;
// re-choosing it every 0.7 s makes the robot cycle between regions as the
// L1 term of the order score follows it). When the filter drops the goal
// and its region still holds frontier cells, the new target waits up to
// regrow_wait_s for the trees to give that region its points again (ours:
// the trees lag the map, and a target chosen at once lies elsewhere and is
// kept until seen; with a 3.5 m LiDAR the robot shuttled between corridors).
// A point no path over the costmap reaches (the trees pass openings
// narrower than the robot: their edge test is the map's, not the
// inflation's) is dropped as navigation's "unreachable" would drop it,
// before it becomes a target (ours: behind a slit the trees found a new
// such point every few seconds, each sent, failed at once and restarted
// the idle clock, so nothing looked through the slit for minutes).
// Done when no point of the trees has been left for idle_done_s and a
// sweep of the map's frontier cells (the frontier baseline's groups,
// sweep_cells) finds none (ours: random trees can miss a corridor). Once
// the trees have been idle that long, the sweeps follow one another
// without a new wait; each swept cell is tried once,
// as a look (navigation may see it through an opening narrower than the
// robot), the one nearest by path first, else the one nearest in a line,
// as the frontier baseline chooses.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

#include "planner/common/frontier_rules.h"
#include "planner/common/frontier_cells.h"
#include "planner/common/goal_tracker.h"
#include "planner/common/known_bounds.h"
#include "planner/common/look_backlog.h"
#include "planner/common/planner.h"
#include "planner/navigation/grid_search.h"

namespace hphs {

struct TdleOptions {
  double stride_m = 0.5;
  int iterations_per_s = 150;     // per tree, per second of simulated time
  double min_spacing_m = 0.5;
  int max_points = 200;
  double max_extra_cost = 2.0;    // costmap soft cost above this (near walls) drops a point
  int info_samples = 5;           // 5 x 5 samples ...
  int info_spacing_cells = 2;     // ... spaced 2 cells apart
  int min_unknown_samples = 5;
  int region_cells = 3;           // 3 x 3 regions
  int region_min_points = 2;
  double region_unknown_share = 0.5;
  int exact_below = 7;            // permutations scored below this many regions
  double ig_radius_m = 1.0;
  double resend_period_s = 0.7;
  // A goal the filter dropped (its neighbourhood seen) in a region that
  // still holds frontier cells (groups of the frontier baseline's size, no
  // phantom) waits up to this long for the trees to offer that region the
  // points that make it take part in the order again: the trees lag the
  // map, and a target chosen meanwhile lies in another region and is kept
  // until it too is seen (a TurtleBot3's 3.5 m LiDAR in a maze: legs of
  // 10 to 16 m between two corridors, each seen 3 m further per visit).
  double regrow_wait_s = 5.0;
  double blacklist_radius_m = 0.5;  // points this close to an unreachable goal are dropped
  double idle_done_s = 20.0;
  // Done once every goal for this long was unreachable, none reached
  // between (planner/common/goal_tracker.h, UnreachableStreak); 0: never.
  double give_up_after_s = 60.0;
  uint64_t seed = 1;              // the trees' sampling
  PhantomOptions phantom;         // the shared rule (set from frontier_rules)
  // The sweep's frontier cells and their groups: the frontier baseline's
  // (app/derived_params.cc derives both for the robot and the map).
  FrontierCellOptions sweep_cells;
  int sweep_min_gain_cells = 50;  // a swept goal reached that maps fewer new cells than this (its cell left open) is a strike ...
  int max_sweep_strikes = 3;      // ... and after this many in a row the sweeps stop
  // The unreached points' looks (set by the registration: where navigation looks from).
  LookBacklogOptions look;
};

struct TdleRegionOrderInput {
  std::vector<Vec2> centres;   // participating regions' centres (m)
  std::vector<Vec2> indices;   // their (column, row) in the 3 x 3 grid
  std::vector<Vec2> previous;  // the previous order's indices
  Vec2 robot;
};

// The best order (indices into centres) by TDLE's score; exposed for tests.
std::vector<int> tdle_order(const TdleRegionOrderInput& in, int exact_below);
double tdle_order_score(const std::vector<int>& order, const TdleRegionOrderInput& in);

// The RRT edge test: walks the cells from a to b. Returns 0 if an occupied
// cell blocks it, 1 if an unknown cell lies on it (b is a frontier point),
// 2 if it runs through free cells only.
int tdle_edge(const OccupancyGrid& map, Vec2 a, Vec2 b);

class TdlePlanner : public Planner {
 public:
  explicit TdlePlanner(const TdleOptions& options) : options_(options), rng_(options.seed) {}
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override { return debug_; }

 private:
  TdleOptions options_;
  std::mt19937_64 rng_;
  // An RRT's nodes with a 1 m bucket grid for nearest-node queries.
  struct Tree {
    std::vector<Vec2> nodes;
    std::unordered_map<uint64_t, std::vector<int>> buckets;
    void reset(Vec2 root);
    void add(Vec2 p);
    size_t nearest(Vec2 p) const;
  };
  Tree global_tree_, local_tree_;
  std::vector<Vec2> points_;  // frontier points, oldest first
  PhantomFrontiers phantom_{options_.phantom};  // the shared rule: no frontier where repeated looks saw nothing
  Blacklist blacklist_;
  // The trees' points no path reached: once the sweep finds no frontier
  // cell, each is looked at (the nearest whose window still holds a
  // frontier cell), as a swept point. Behind a slit narrower than the
  // robot the room's frontier cells border the wall and no path reaches
  // them either, and its mouth's group is smaller than the sweep's minimum.
  LookBacklog unreached_{options_.look};
  std::vector<Vec2> reached_;  // goals reached while still frontier points
  std::vector<Vec2> previous_order_;
  bool started_ = false;
  double last_time_ = 0.0, last_found_s_ = 0.0, last_goal_s_ = -1e9;
  // The pursued goal was dropped by the filter: its region, and until when
  // the choice waits for points there (regrow_wait_s; -1: no wait).
  int dropped_region_ = -1;
  double wait_until_s_ = -1.0;
  double iteration_credit_ = 0.0;
  GoalTracker goal_;
  UnreachableStreak streak_;
  PlannerDebug debug_;
  KnownBounds known_;

  void grow(Tree* tree, const OccupancyGrid& map, const Box2& box, bool local, Vec2 robot);
  // The stages of plan(), in order.
  // Sampling: both trees grow by the iterations the time since the last cycle allows.
  void grow_trees(const OccupancyGrid& map, const Box2& box, Vec2 robot, double t);
  // Events: navigation's reports about the goal (blacklist, reached points, sweep strikes).
  void take_events(const PlannerInput& in);
  // Filter: drops blacklisted points and those keep_point rejects now.
  void filter_points(const PlannerInput& in);
  // Reachability: a new point no path over the costmap reaches is dropped
  // (and blacklisted) before it is a target, as navigation's verdict on
  // it would drop it.
  void drop_unreachable(const PlannerInput& in);
  std::vector<Vec2> reachable_;  // points a path was found to
  // Before "done": a sweep of the map's frontier cells adds the nearest one.
  void sweep_if_idle(const PlannerInput& in);
  bool swept(Vec2 p) const;  // p is a point the sweep added
  // Segmentation: region_cells x region_cells regions over the known box.
  struct RegionGrid {
    Box2 box;
    int g = 3;
    double cw = 0.0, ch = 0.0;  // a region's width and height (m)
    int region_of(Vec2 p) const {
      int cx = std::clamp(static_cast<int>((p.x - box.min_x) / cw), 0, g - 1);
      int cy = std::clamp(static_cast<int>((p.y - box.min_y) / ch), 0, g - 1);
      return cy * g + cx;
    }
    Box2 box_of(int r) const {
      const int cx = r % g, cy = r / g;
      return {box.min_x + cx * cw, box.min_y + cy * ch, box.min_x + (cx + 1) * cw, box.min_y + (cy + 1) * ch};
    }
  };
  RegionGrid region_grid(const Box2& box) const;
  // The regions taken, ordered by DTW against the previous order; the
  // first that holds points, and the next one's centre (or the robot).
  void order_regions(const OccupancyGrid& map, const RegionGrid& grid, Vec2 robot, int* region, Vec2* toward);
  // Selection: the target in that region by 0.5 z(G) + 0.5 z(IG) - M.
  PlannerDecision select_target(const PlannerInput& in, const RegionGrid& grid, int region, Vec2 toward);
  void add_point(Vec2 p);
  // A frontier cell of the whole map, in a group of the frontier
  // baseline's minimum size, not a phantom, not within blacklist_radius_m
  // of a cell swept before: the nearest by path, else the nearest in a
  // straight line (behind an opening no path passes); false if none.
  bool sweep_frontier_cells(const PlannerInput& in, Vec2* out);
  // Groups frontier_cells_ (sweep_cells' radius) into sweep_group_of_ and
  // sweep_sizes_, which the two tests below read.
  void group_sweep_cells(const OccupancyGrid& map);
  // A frontier cell in a group of at least sweep_cells' minimum, not a
  // phantom; sweepable, besides, not near a cell swept before.
  bool in_sweep_group(const OccupancyGrid& map, int cell) const;
  bool sweepable(const OccupancyGrid& map, int cell) const;
  // Some cell of the region is in a sweep group (regrow_wait_s).
  bool region_has_frontier(const OccupancyGrid& map, const Box2& region);
  std::vector<uint8_t> frontier_cells_;
  std::vector<int> sweep_group_of_, sweep_sizes_;
  GridSearch search_;
  std::vector<Vec2> swept_;  // the points the sweep added (each tried once)
  int sweep_known_before_ = 0;  // known cells when the last swept goal was sent
  int sweep_strikes_ = 0;       // swept goals reached that mapped next to nothing
  int frontier_generation_ = -1;
  bool keep_point(const OccupancyGrid& map, const Costmap& costmap, Vec2 p) const;
};

}  // namespace hphs
