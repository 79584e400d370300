// An example planner built outside hphs-sim: the nearest frontier by
// straight-line distance, with an information-gain tie-break.
//
// Each cycle it keeps the map's frontier cells up to date with hphs-sim's
// shared helper (update_frontier_cells: unknown cells with enough unknown
// and free neighbours), drops the phantoms every planner drops
// (PhantomFrontiers), and groups the cells. Every group of at least
// min_group_cells offers the cell nearest to the robot in a straight line;
// among the groups no farther than tie_margin_m beyond the nearest, the
// largest (the most unknown boundary: the information gain) wins. A goal
// is kept while navigation pursues it and it is still a frontier; one
// found unreachable, reached without clearing, or held longer than
// progress_timeout_s is blacklisted. Done after done_confirm_cycles cycles
// in a row without a goal.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/common/frontier_rules.h"
#include "planner/common/frontier_cells.h"
#include "planner/common/goal_tracker.h"
#include "planner/common/planner.h"

namespace nearest {

struct NearestOptions {
  int min_unknown_neighbours = 3;   // a frontier cell is unknown with this many unknown ...
  int min_free_neighbours = 3;      // ... and this many free 8-neighbours
  int min_group_cells = 5;          // smaller groups are ignored (cells)
  double tie_margin_m = 1.0;        // groups this much farther than the nearest still compete on gain (m)
  double goal_check_radius_m = 0.5; // the goal stays while a frontier cell lies this close (m)
  double blacklist_radius_m = 1.0;  // frontier cells this close to a dropped goal are ignored (m)
  double progress_timeout_s = 30.0; // a goal held this long is dropped (s)
  int done_confirm_cycles = 10;     // done after this many cycles in a row without a goal
  hphs::PhantomOptions phantom;     // hphs-sim's shared rule (frontier_rules in its configs)
};

class NearestPlanner : public hphs::Planner {
 public:
  explicit NearestPlanner(const NearestOptions& options);
  hphs::PlannerDecision plan(const hphs::PlannerInput& input) override;
  hphs::PlannerDebug debug() const override { return debug_; }

 private:
  NearestOptions options_;
  hphs::FrontierCellOptions cells_;      // what update_frontier_cells reads
  hphs::PhantomFrontiers phantom_;
  int generation_ = -1;
  std::vector<uint8_t> flags_, live_;  // frontier cells; without phantoms
  std::vector<int> group_of_, sizes_;
  hphs::Blacklist blacklist_;    // places given up on
  hphs::GoalTracker goal_;       // the goal handed to navigation, and its id
  int idle_cycles_ = 0;
  hphs::PlannerDebug debug_;

  bool near_frontier(const hphs::OccupancyGrid& map, hphs::Vec2 p) const;
};

}  // namespace nearest
