// Goal-to-wheels navigation shared by every planner: A* on the costmap, a
// look-ahead waypoint along the path, regulated pure pursuit within the
// robot's limits (in the spirit of Nav2's: slower on tight curves and near
// obstacles, and every command's arc checked against the map before it is
// given), re-planning when the map blocks the path, stuck recovery and a
// progress watchdog. The robot does not touch what its map shows.
// A goal it cannot reach is reported back as a NavEvent so the planner can
// drop it.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <unordered_set>
#include <vector>

#include "planner/navigation/costmap.h"
#include "planner/navigation/grid_search.h"
#include "planner/navigation/nav_event.h"
#include "sim/core/geometry.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

struct NavigationOptions {
  CostmapOptions costmap;
  double max_speed_mps = 2.0;      // limits the follower respects (the robot's)
  double max_yaw_rate_dps = 90.0;
  double max_accel_mps2 = 2.5;
  double max_yaw_accel_dps2 = 360.0;
  double lookahead_m = 1.5;        // waypoint distance along the path (published code: 15 poses at 0.1 m)
  double goal_tolerance_m = 0.5;
  double goal_snap_radius_m = 1.0; // a goal in an inflated cell moves to the nearest free one
  // Re-plan policy. A* runs on a new goal, when the path ahead is blocked
  // (a mapped obstacle on it, or the inflation over it), when the robot has
  // strayed from it, and, at most every replan_period_s, when the map has
  // changed inside the path's corridor (within the costmap's soft radius of
  // the path ahead: the cells whose change alters the path's own cost).
  // A path through space that did not change is not searched again.
  // periodic_replan restores the old policy: A* every replan_period_s
  // whatever changed (rejected as the default: 44 % of all A* calls on
  // indoor 2, most of them returning the path already held).
  double replan_period_s = 1.0;
  bool periodic_replan = false;
  double rotate_in_place_deg = 60.0;  // heading error above which the robot turns on the spot
  double stuck_window_s = 4.0;     // no progress of stuck_distance_m within this window: stuck
  double stuck_distance_m = 0.25;
  double recovery_backoff_s = 0.8;
  double recovery_speed_mps = 0.3;  // the back-off's reverse speed
  double recovery_turn_s = 1.0;
  int max_recoveries = 2;          // per goal; then the goal is reported unreachable
  // Progress watchdog (move_base's planner patience, for every planner):
  // a goal whose planned path has not become progress_distance_m shorter
  // than its best within progress_timeout_s is reported unreachable. It
  // catches a robot that moves but gets nowhere (oscillating at a gap).
  double progress_timeout_s = 30.0;
  double progress_distance_m = 0.5;
  // Regulated pure pursuit with collision checking. Every command's arc,
  // over arc_check_s of travel plus the stopping distance, must keep the
  // body (CostmapOptions::body_radius_m) this far from every occupied map
  // cell (the cell's square, not its centre); otherwise a nearer path point
  // or a slower speed is tried, and at last the robot turns on the spot
  // (a circle turning cannot touch anything). A robot already closer may
  // only move so that it does not get closer.
  double safety_margin_m = 0.05;
  // Where no arc keeps safety_margin_m (a passage the costmap admits but
  // narrower than the body plus twice the margin), the robot drives at
  // min_speed_mps keeping this smaller margin instead (m).
  double tight_margin_m = 0.015;
  double arc_check_s = 0.5;
  // Proximity regulation: with the body's clearance below slow_clearance_m
  // the speed falls linearly, to min_speed_mps at contact.
  double slow_clearance_m = 0.5;
  double min_speed_mps = 0.25;
  // Curvature regulation: on an arc tighter than this radius the speed
  // scales with radius / regulated_radius_m.
  double regulated_radius_m = 1.0;
  // A goal no path reaches (behind an opening narrower than the robot, in
  // a room seen only through a window) is still worth a look: navigation
  // drives to the reachable free cell nearest by path from which the goal
  // lies within view_point_range_m, in line of sight through cells not mapped
  // occupied, and whose sight line crosses unknown cells at or just past
  // the goal (so looking from there maps something). 0 turns it off: such
  // goals are reported unreachable at once.
  double view_point_range_m = 9.5;
  // Of the view points at most this much farther by path than the nearest,
  // the one whose look could map the most unknown cells is taken (m; 0: the
  // nearest).
  double view_point_slack_m = 3.0;
};

// View points, shared by navigation's looks and the planners that choose
// which goal to look at next (planner/common/look_backlog.h).
//
// From `from`, the line to `goal` crosses no occupied cell and meets an
// unknown one on the way or within two cells beyond the goal, within
// range_m: a look from there maps something.
bool view_reveals(const OccupancyGrid& map, CellIndex from, CellIndex goal, double range_m);
// The first cell a Dijkstra from `start` over known-free traversable cells
// settles that sees one of `goals` (view_reveals), never within
// min_from_robot_m of `robot` (the scan just taken there already shows what
// that place sees): the index of the goal it sees (the first of them in
// `goals`), *cell the view point; -1 if none.
int nearest_view_point(GridSearch* search, const Costmap& costmap, CellIndex start, Vec2 robot,
                       const std::vector<CellIndex>& goals, double range_m, double min_from_robot_m,
                       CellIndex* cell);

struct DriveCommand {
  double v_mps = 0.0;
  double w_radps = 0.0;
};

// The path a robot with o's limits (speed, yaw rate, their accelerations)
// drives from speed v0 and yaw rate w0 when given cmd for o.arc_check_s,
// then braked to a stop along cmd's curvature, and 0.1 m beyond: visit
// sees a pose every step_m or less and returns false to stop (then so does
// drive_arc). Navigation checks every command's arc along it.
bool drive_arc(const Pose2& pose, double v0, double w0, DriveCommand cmd, const NavigationOptions& o,
               double step_m, const std::function<bool(const Pose2&)>& visit);

class Navigation {
 public:
  explicit Navigation(const NavigationOptions& options);

  // look: if no path reaches the goal, drive to a view point of it (see
  // view_point_range_m) instead of reporting it unreachable. goal_id comes
  // back in every NavEvent about this goal. tolerance_m > 0: the goal is
  // reached this close instead of within goal_tolerance_m.
  void set_goal(Vec2 goal, bool look = false, uint64_t goal_id = 0, double tolerance_m = 0.0);
  void clear_goal();
  bool active() const { return active_; }
  Vec2 goal() const { return goal_; }

  // Brings the costmap up to date after the map changed inside [lo, hi].
  void map_updated(const OccupancyGrid& map, CellIndex lo, CellIndex hi);
  // The same from the cells whose class changed (the mapper's last insert).
  void map_updated(const OccupancyGrid& map, const std::vector<CellChange>& changes);

  // One control step at time_s. Appends goal events (reached, unreachable).
  DriveCommand update(const Pose2& pose, double time_s, std::vector<NavEvent>* events);

  const Costmap& costmap() const { return costmap_; }
  const std::vector<Vec2>& path() const { return path_; }
  int replans() const { return replans_; }

 private:
  enum class Mode { kFollow, kBackOff, kTurn };
  NavigationOptions options_;
  Costmap costmap_;
  GridSearch search_;
  const OccupancyGrid* map_ = nullptr;
  bool active_ = false;
  bool need_plan_ = false;
  bool blocked_check_ = false;
  Vec2 goal_;
  uint64_t goal_id_ = 0;
  double tolerance_m_ = 0.5;  // this goal's (set_goal)
  std::vector<Vec2> path_;
  size_t path_index_ = 0;
  double last_plan_s_ = -1e9;
  int recoveries_ = 0;
  int replans_ = 0;
  Mode mode_ = Mode::kFollow;
  double mode_until_s_ = 0.0;
  double turn_sign_ = 1.0;
  std::deque<std::pair<double, Vec2>> history_;
  double best_remaining_m_ = 0.0;  // shortest planned path to the goal so far
  double best_since_s_ = 0.0;      // when it last became progress_distance_m shorter
  bool progress_started_ = false;
  // The cells the robot's centre has been on (global, x << 32 | y): when no
  // path reaches the goal, one along them is tried, for a robot that came
  // through a passage its map has since closed (a slit barely wider than
  // its body, mapped at the cell size).
  std::unordered_set<uint64_t> trail_;

  double last_t_ = -1.0;
  double v_est_ = 0.0;  // the robot's speed, from the commands and its acceleration limit
  double w_est_ = 0.0;  // its yaw rate, the same way (the yaw acceleration limit)
  double last_kappa_ = 0.0;  // the curvature of the last arc driven (checked)

  bool plan(const Pose2& pose);
  // Corridor of the current path: per map cell, the plan that marked it
  // (corridor_plan_) and the last path index within the soft radius of it
  // (corridor_index_). A change at a cell marked by this plan at an index
  // not yet passed touches the path ahead.
  std::vector<uint32_t> corridor_plan_;
  std::vector<uint32_t> corridor_index_;
  uint32_t plan_id_ = 0;
  int corridor_generation_ = -1;  // the map window the corridor was marked in
  bool corridor_changed_ = false;
  void mark_corridor(const std::vector<CellIndex>& cells);
  void note_changes(const std::vector<CellChange>& changes);
  // Length (m) of the path still ahead of the robot at p.
  double remaining_m(Vec2 p) const;
  // The progress watchdog (progress_timeout_s): false if the goal is dropped.
  bool progress_ok(double remaining, double t);
  double off_path_m_ = 0.0;  // the robot's distance to the nearest path point (last follow())
  // The view point for a goal cell no path reaches (see view_range_m):
  // the first cell a Dijkstra from `start` settles that sees `goal`, not
  // within goal_tolerance_m of `robot`: the scan just taken there already
  // shows what that place sees, so a look from it maps nothing new (behind
  // a slit, such looks were "reached" at once, one goal after another,
  // until the planner gave up on the room; hazards worlds).
  bool find_view_cell(CellIndex start, Vec2 robot, CellIndex goal, CellIndex* out);
  bool look_ = false;      // the goal may be looked at from a view point
  bool viewing_ = false;   // the current path ends at a view point of the goal
  CellIndex view_cell_;
  // Distance (m) from p to the nearest occupied cell's square, or `cap` if
  // none lies closer.
  double clearance(Vec2 p, double cap) const;
  // The arc driven with (v, w) from pose keeps the required clearance.
  bool arc_safe(const Pose2& pose, double v, double w, double start_clearance, double margin_m) const;
  DriveCommand command(const Pose2& pose, double t, std::vector<NavEvent>* events);
  // command()'s stages: the goal reached; a recovery under way (back off,
  // then turn); the path kept (re-planned when due, the progress
  // watchdog); the stuck check. Each returns the command if it decides it.
  bool at_goal(Vec2 p) const;
  std::optional<DriveCommand> recovery_step(const Pose2& pose, double t);
  std::optional<DriveCommand> keep_path(const Pose2& pose, double t, std::vector<NavEvent>* events);
  std::optional<DriveCommand> stuck_check(Vec2 p, double t, std::vector<NavEvent>* events);
  // The back-off recovery, begun from p at t (the one place that starts it).
  DriveCommand begin_recovery(Vec2 p, double t);
  DriveCommand follow(const Pose2& pose);
  DriveCommand track(const Pose2& pose, Vec2 target, double clearance, bool* rotate) const;
  bool path_blocked() const;
  bool segment_clear(Vec2 a, Vec2 b) const;
  bool start_boxed_ = false;  // the last plan started inside the inflation
  Vec2 last_pos_;             // the robot at the last update
  Vec2 recovery_pos_;         // ... when the last recovery began
  void fail(std::vector<NavEvent>* events);
};

}  // namespace hphs
