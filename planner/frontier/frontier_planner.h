// The frontier-based baseline (Orsulic et al. 2019 detection, Yamauchi's
// goal choice; see ../shared/paper/baselines.md).
//
// Dense frontier cells: unknown cells with at least min_unknown unknown and
// min_free free 8-neighbours, kept incrementally: after each scan only the
// changed box (dilated by one cell) is re-evaluated. Goal: the frontier
// group (8-connected up to one-cell gaps, at least min_group_cells) nearest by path distance;
// groups reached without clearing, found unreachable or without progress
// are blacklisted. Done when no reachable frontier group is left for
// done_confirm_cycles cycles in a row.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "planner/common/frontier_cells.h"
#include "planner/common/frontier_rules.h"
#include "planner/common/goal_tracker.h"
#include "planner/navigation/grid_search.h"
#include "planner/common/planner.h"

namespace hphs {

// The dense predicate and the grouping (min_unknown_neighbours,
// min_free_neighbours, group_radius_cells, min_group_cells) are the shared
// frontier cells' (planner/common/frontier_cells.h).
struct FrontierOptions : FrontierCellOptions {
  double blacklist_radius_m = 1.0;  // frontier cells this close to a blacklisted goal are ignored
  double progress_timeout_s = 30.0; // a goal held this long is blacklisted (explore_lite default)
  double goal_check_radius_m = 0.5; // the goal stays valid while a frontier cell lies this close
  int done_confirm_cycles = 10;     // done only after this many cycles in a row without a goal
  // Done once every goal for this long was unreachable, none reached
  // between (planner/common/goal_tracker.h, UnreachableStreak); 0: never.
  double give_up_after_s = 60.0;
  // A look (a goal no path reaches, seen from a view point) that mapped at
  // least this many cells is not blacklisted although its goal is still a
  // frontier: behind a slit each view maps one wedge of the room, and the
  // next look at the same place is taken from elsewhere [ours].
  int look_min_gain_cells = 50;
  // Before the exploration is declared done, a group of at least this
  // many open edge cells (frontier_cells.h) also counts: a 3.5 m sensor
  // maps a door's far side as a patch whose dense cells break into groups
  // smaller than min_group_cells. 0 = off [ours].
  int open_edge_min_cells = 10;
  PhantomOptions phantom;           // the shared rule: no frontier where repeated looks saw nothing
};

class FrontierPlanner : public Planner {
 public:
  explicit FrontierPlanner(const FrontierOptions& options) : options_(options) {}
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override { return debug_; }

 private:
  FrontierOptions options_;
  std::vector<uint8_t> flags_;  // the dense predicate, kept incrementally
  std::vector<uint8_t> live_;   // ... without phantoms (PhantomFrontiers), each cycle
  PhantomFrontiers phantom_{options_.phantom};
  int generation_ = -1;  // the map window's, when flags_ was last sized
  KnownBounds known_;    // the known cells' box: every dense frontier cell lies within one cell of it
  Blacklist blacklist_;
  GoalTracker goal_;
  UnreachableStreak streak_;
  GridSearch search_;
  bool last_search_failed_ = false;  // nearest_by_path found no cell last time
  PlannerDebug debug_;
  std::vector<int> group_of_;  // each live cell's group
  std::vector<int> sizes_;     // each group's cell count
  std::vector<uint8_t> open_;  // live cells in a big-enough group of open edge cells; empty but in the last search
  int idle_cycles_ = 0;
  bool looking_ = false;       // the goal is a look
  int known_before_look_ = 0;  // known cells when it was handed over

  // plan()'s stages, in order.
  void detect(const PlannerInput& in);
  void review_goal(const PlannerInput& in);
  void group(const OccupancyGrid& map);
  std::optional<Vec2> nearest_by_path(const Costmap& cm, CellIndex start);
  std::optional<Vec2> nearest_in_line(const OccupancyGrid& map, Vec2 robot) const;

  bool admissible(const OccupancyGrid& map, int cell) const;  // live, in a big-enough group (or open_), not blacklisted
  bool blacklisted(Vec2 p) const { return blacklist_.near(p, options_.blacklist_radius_m); }
  bool goal_still_frontier(const OccupancyGrid& map) const;
};

}  // namespace hphs
