// The interface between an exploration planner and the closed loop.
//
// A planner sees only what a real robot would: the occupancy map, its pose,
// the latest LiDAR scan and what navigation reported. It answers with a
// goal, "keep going", or "done". Planners are values constructed from
// their options; a unit test can drive one from a hand-made grid.
#pragma once

#include <string>
#include <vector>

#include "planner/navigation/nav_event.h"
#include "sim/core/geometry.h"
#include "sim/core/scan.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

class Costmap;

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
  static PlannerDecision keep() { return {}; }
  static PlannerDecision go(Vec2 g) { return {Kind::kGoal, g}; }
  static PlannerDecision look_at(Vec2 g) { return {Kind::kGoal, g, true}; }
  static PlannerDecision done() { return {Kind::kDone, {}}; }
  static PlannerDecision fail() { return {Kind::kFail, {}}; }
};

// What a planner wants drawn or logged about its last cycle.
struct PlannerDebug {
  std::vector<Vec2> frontiers;
  std::vector<int> frontier_kinds;  // planner-specific labels, one per frontier (may be empty)
  std::vector<std::string> kind_names;  // the name of each label value, indexed by it
  bool has_target = false;
  Vec2 target;
  // Subregions (HPHS): rectangles, and per rectangle 0 filtered out (no
  // frontier), 1 remaining, 2 the one being visited.
  std::vector<Box2> regions;
  std::vector<int> region_states;
  std::vector<int> order;  // indices into regions: the arranged visiting order
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlannerDecision plan(const PlannerInput& input) = 0;
  virtual PlannerDebug debug() const { return {}; }
};

}  // namespace hphs
