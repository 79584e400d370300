// The interface between an exploration planner and the closed loop.
//
// A planner sees only what a real robot would: the occupancy map, its pose,
// the latest LiDAR scan and what navigation reported. It answers with a
// goal, "keep going", or "done". Planners are values constructed from
// their options; a unit test can drive one from a hand-made grid.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "planner/navigation/nav_event.h"
#include "sim/core/geometry.h"
#include "sim/core/scan.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

class Costmap;

// What a planner is given each cycle. The pointers stay valid for the call
// only. Which may be null:
//   map      never (check_input).
//   costmap  never in the closed loop; a unit test may leave it null for a
//            planner that does without (HPHS: straight-line distances).
//   scan     never in the closed loop (the latest LiDAR revolution); a unit
//            test may leave it null for a planner that does without.
//   changes  whenever the cells that changed are not known (see below).
struct PlannerInput {
  const OccupancyGrid* map = nullptr;
  const Costmap* costmap = nullptr;  // inflated map shared with navigation, up to date
  Pose2 pose;
  const Scan* scan = nullptr;
  double time_s = 0.0;
  bool navigating = false;           // navigation is pursuing the current goal
  std::vector<NavEvent> events;      // since the previous cycle
  // Global cells the map changed in since the previous cycle (inclusive);
  // incremental planners re-evaluate only there (everything when the map's
  // window grew, which its generation() tells).
  CellIndex dirty_lo, dirty_hi;
  // The cells whose class changed since the previous cycle; null when
  // unknown (then the dirty box, or everything after a window change).
  const std::vector<CellChange>* changes = nullptr;
};

struct PlannerDecision {
  // kFail: the planner cannot go on (a Python planner raised, and said
  // why); the run ends with status "failed" and its outputs are not written.
  enum class Kind { kKeep, kGoal, kDone, kFail };
  Kind kind = Kind::kKeep;
  Vec2 goal;
  // If no path reaches the goal, navigation may drive to a place that sees
  // it instead (NavigationOptions::view_point_range_m): for a planner whose
  // remaining frontiers lie behind openings narrower than the robot.
  bool look = false;
  // Handed to navigation with the goal and echoed in its NavEvents
  // (GoalTracker gives each goal a new one); 0 for planners that match
  // reports by position.
  uint64_t goal_id = 0;
  // How close the robot must come for the goal to count as reached (m);
  // 0: navigation's goal_tolerance_m. For a planner whose goal is a pose
  // that must be taken, not a place to be near (the oracle's viewpoints).
  double tolerance_m = 0.0;
  static PlannerDecision keep() { return {}; }
  static PlannerDecision go(Vec2 g) { return {Kind::kGoal, g}; }
  static PlannerDecision look_at(Vec2 g) { return {Kind::kGoal, g, true}; }
  static PlannerDecision done() { return {Kind::kDone, {}}; }
  static PlannerDecision fail() { return {Kind::kFail, {}}; }
};

// A subregion's state in a planner's drawing (the debug log writes the
// number).
enum class RegionState : int { kFiltered = 0, kRemaining = 1, kVisiting = 2 };

// What a planner wants drawn or logged about its last cycle.
struct PlannerDebug {
  std::vector<Vec2> frontiers;
  std::vector<int> frontier_kinds;  // planner-specific labels, one per frontier (may be empty)
  std::vector<std::string> kind_names;  // the name of each label value, indexed by it
  bool has_target = false;
  Vec2 target;
  // Subregions (HPHS, TDLE, TARE): rectangles, and per rectangle whether it
  // is filtered out (no frontier), remaining, or the one being visited.
  std::vector<Box2> regions;
  std::vector<RegionState> region_states;
  std::vector<int> order;  // indices into regions: the arranged visiting order
};

// plan()'s check on entry: the map, and the costmap and the scan where the
// planner needs them, are not null. A null one is the caller's bug, not a
// user's input: the process stops naming the planner and the field.
inline void check_input(const PlannerInput& in, const char* planner, bool needs_costmap, bool needs_scan) {
  const char* missing = in.map == nullptr                        ? "map"
                        : needs_costmap && in.costmap == nullptr ? "costmap"
                        : needs_scan && in.scan == nullptr       ? "scan"
                                                                 : nullptr;
  if (missing == nullptr) return;
  std::fprintf(stderr, "%s: plan() was given no %s (planner/common/planner.h, PlannerInput)\n", planner, missing);
  std::abort();
}

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlannerDecision plan(const PlannerInput& input) = 0;
  virtual PlannerDebug debug() const { return {}; }
};

}  // namespace hphs
