// Goals that no path reached, kept so that each gets one look before a
// planner declares the exploration done.
//
// What a planner drops as unreachable often lies behind an opening the
// robot does not fit through (a slit, a window, a gap between furniture):
// the LiDAR sees through it, and the area behind is observable although no
// path leads there. Dropping such a goal for good, as the published
// planners do, ends the run short of what the robot could map. Looking at
// every unreachable goal the moment it fails costs travel for places that
// later views cover anyway, so the looks wait for the end: when a planner
// has nothing left, it asks the backlog for the goal whose place still
// borders unknown space and whose view point is nearest by path (given a
// costmap; else the goal nearest in a straight line: the nearest goal is
// often seen from the far side of a wall, and looks taken in that order
// shuttled the robot between a corridor and a slit, hazards world 81), hands it to navigation as a look-at goal
// (navigation drives to a view point from which a line of sight reaches
// it, or reports it unreachable), and reports how much the look mapped.
// Looks that map next to nothing are strikes; after max_strikes in a row
// the backlog stays empty (what is left are slivers no view resolves).
#pragma once

#include <vector>

#include "planner/navigation/costmap.h"
#include "planner/navigation/grid_search.h"
#include "sim/core/geometry.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

struct LookBacklogOptions {
  double window_half_m = 0.3;  // a goal is still worth a look while this window holds a frontier cell
  double merge_radius_m = 0.6; // a goal this close to one already kept (or tried) is the same place
  int min_gain_cells = 50;     // a look that maps fewer new cells than this is a strike
  int max_strikes = 3;         // strikes in a row that end the looks
  double max_distance_m = 1e9; // goals farther than this (straight line) from the robot are not worth the drive
  // Set by the planners' registrations from navigation's options
  // (view_point_range_m, goal_tolerance_m): where navigation will look
  // from. 0: the order is by straight-line distance alone.
  double view_range_m = 0.0;
  double view_min_from_robot_m = 0.0;
};

struct NavigationOptions;
// The view-point fields of *o from navigation's options (left as they are
// when navigation is null: a planner made without one).
void take_view_points(const NavigationOptions* navigation, LookBacklogOptions* o);

class LookBacklog {
 public:
  explicit LookBacklog(const LookBacklogOptions& options = {}) : options_(options) {}

  // A goal navigation could not reach.
  void add(Vec2 goal);
  // The nearest kept goal (straight line from `robot`) whose window still
  // holds a frontier cell (free beside unknown): that cell, to be looked
  // at. False when none is left or the strikes ran out. The goal is taken
  // off the backlog.
  // With a costmap (and view_range_m set), the goal taken is the one whose
  // view point navigation would reach first (nearest_view_point); when
  // none has one, the nearest in a straight line, as without.
  bool next(const OccupancyGrid& map, Vec2 robot, Vec2* out, const Costmap* costmap = nullptr);
  // The look at the goal `next` returned ended. `reached`: navigation got
  // to its view point (a look that found no view point cost nothing and is
  // no strike); `known_gain` is how many cells it turned from unknown to known.
  void looked(bool reached, int known_gain);

  bool exhausted() const { return strikes_ >= options_.max_strikes; }
  size_t size() const { return goals_.size(); }

 private:
  LookBacklogOptions options_;
  GridSearch search_;
  std::vector<Vec2> goals_;  // not tried yet
  std::vector<Vec2> tried_;
  int strikes_ = 0;
};

// Cells of `map` that are not unknown (a cheap measure of what a look mapped).
int known_cell_count(const OccupancyGrid& map);
// A free cell with an unknown 4-neighbour (a frontier cell in the plain sense).
bool borders_unknown(const OccupancyGrid& map, CellIndex c);

}  // namespace hphs
