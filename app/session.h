// One exploration as a value that can be stepped: the closed loop of
// app/runner.h (physics, LiDAR, mapper, planner, navigation, measured
// against ground truth) cut into its stages, so that a caller outside the
// loop (the Python module, python/) can drive the robot itself, hand goals
// to navigation, or let a planner run, one tick or one LiDAR period at a
// time. run_exploration() is a loop over advance_tick().
//
// A tick has two stages, in this order:
//   sense   on a LiDAR tick: the scan, the map update, navigation's map,
//           the trajectory row and, with a planner, one planner cycle
//           (which may end the run "complete");
//   act     coverage sampling, the end checks (timeout, stuck, a stop
//           request), then one physics step under the command of
//           navigation or of the caller, contacts and distance.
// Between calls the session rests after a sense stage (the observations
// are those of the last scan) or at the start of a tick.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/config.h"
#include "app/runner.h"
#include "planner/navigation/navigation.h"
#include "planner/common/planner.h"
#include "sim/truth/ground_truth.h"
#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/odometry.h"
#include "sim/truth/sensor_faults.h"
#include "sim/truth/physics.h"
#include "sim/truth/world.h"

namespace hphs {

// What a session calls while it runs; every member is optional.
struct SessionHooks {
  std::function<void(const Progress&)> progress;  // about once per simulated second
  std::function<bool()> should_stop;              // true ends the run "interrupted"
  std::function<void(const CycleView&)> on_cycle; // after every planner cycle
};

class Session {
 public:
  // The registered planner `planner_name` (make_planner()); an empty name
  // runs without a planner: the caller drives (act(), set_goal()). Throws
  // InputError for a wedged start, an open scene or an unknown planner.
  // `world` and `config` are copied.
  Session(const World& world, const RunConfig& config, const std::string& planner_name, uint64_t seed,
          SessionHooks hooks = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The sense stage of the current tick (once; a no-op off LiDAR ticks).
  void sense();
  // The act stage: the end checks, then one physics step driven by
  // `command` or, without one, by navigation. Senses first if the tick
  // has not been. Does nothing once finished().
  void act(const std::optional<DriveCommand>& command = std::nullopt);
  // sense() and act(): one tick of the loop.
  void advance_tick() { act(); }
  // Acts until the next LiDAR tick has been sensed (one LiDAR period) or
  // the run ends: the unit of Python's step(v, w).
  void run_scan_cycle(const std::optional<DriveCommand>& command = std::nullopt);
  // Hands a goal to navigation, as a planner's decision would; returns the
  // id navigation's reports about it (last_events()) carry.
  uint64_t set_goal(Vec2 goal, bool look = false) {
    nav_.set_goal(goal, look, ++caller_goal_id_);
    return caller_goal_id_;
  }

  bool finished() const { return status_ != RunStatus::kRunning; }
  RunStatus status() const { return status_; }
  // Ends a running session now with `status` (for a caller's own limits).
  void stop(RunStatus status);
  // Stops a running session ("interrupted") and gives its result().
  RunResult finish();
  // The run's result so far, as the run would end now (status "running"
  // while it runs): what write_run_files() writes. A copy.
  RunResult result() const;

  // Observations, valid until the next call that advances the session.
  const World& world() const { return world_; }
  const RunConfig& config() const { return config_; }
  const OccupancyGrid& map() const { return mapper_.grid(); }
  const Costmap& costmap() const { return nav_.costmap(); }
  const Scan& scan() const { return scan_; }
  // The true pose (physics).
  Pose2 pose() const { return physics_.pose(); }
  // The robot's belief about its pose: the true pose with perfect
  // localisation (the default), odometry (corrected by scan matching)
  // otherwise (RunConfig::odometry).
  Pose2 estimate() const { return localised_ ? odometry_.estimate() : physics_.pose(); }
  // The pose the last scan was inserted at (what the planner saw): the
  // estimate at that scan.
  Pose2 scan_pose() const { return pose_; }
  double speed_mps() const { return physics_.speed_mps(); }
  const std::vector<NavEvent>& last_events() const { return last_events_; }
  // The cells the last scan's insert changed (the map's own list).
  const std::vector<CellChange>& last_changes() const { return mapper_.last_changes(); }
  int collisions() const { return physics_.collisions(); }
  bool navigating() const { return nav_.active(); }
  Planner* planner() { return planner_.get(); }
  const GroundTruth& truth() const { return truth_; }

  // The figures so far (summary.json's, the current ones).
  int64_t tick() const { return tick_; }
  double dt() const { return dt_; }
  int64_t scan_ticks() const { return scan_ticks_; }
  double sim_time_s() const { return tick_ * dt_; }
  double distance_m() const { return distance_m_; }
  // Observable cells mapped, and that over the observable region.
  int known_cells() const;
  double completion() const;
  double cell_area_m2() const { return cell_area_; }
  const RunSummary& summary() const { return result_.summary; }
  const std::vector<TrajectoryRow>& trajectory() const { return result_.trajectory; }
  const std::vector<CoverageRow>& coverage() const { return result_.coverage; }

 private:
  // Appends a coverage row for `tick` to *r (and its t90..t99); returns
  // the observable cells mapped.
  int append_coverage(int64_t tick, RunResult* r) const;
  double record_coverage(int64_t tick);
  void plan_cycle(double t);
  // An obstacle felt at p (a bumper's contact, a stall), marked in the map
  // at the bottom of the body, below any LiDAR plane.
  void mark_felt(Vec2 p);
  // The bumper (robot.bumper): marks this step's front contacts in the map.
  void feel_contacts(const Pose2& truth);
  // Stall detection (robot.stall_window_s): `v` the forward speed this
  // step asked for, `belief` the estimated pose after it.
  void feel_stall(double v, const Pose2& belief);

  const World world_;
  const RunConfig config_;
  const uint64_t seed_;
  SessionHooks hooks_;
  std::chrono::steady_clock::time_point wall_start_;
  double dt_;
  int64_t scan_ticks_, max_ticks_, stuck_ticks_, coverage_ticks_;
  double cell_area_;
  bool trace_;

  Physics physics_;
  Lidar lidar_;
  SensorFaults faults_;
  // Perfect localisation when false: the estimate is the true pose and
  // nothing of the layer below runs (the outputs are those without it).
  const bool localised_;
  Odometry odometry_;
  Mapper mapper_;
  // The scan matcher's finer map of the same scans (scan_matching.
  // refine_resolution_m), when matching is on.
  std::optional<Mapper> refine_map_;
  Navigation nav_;
  GroundTruth truth_;
  KnownCount known_count_{truth_};  // the region cells the map knows, from each insert's changes
  std::unique_ptr<Planner> planner_;

  RunResult result_;
  Scan scan_;
  std::vector<NavEvent> events_;       // navigation's reports since the last scan
  std::vector<NavEvent> last_events_;  // those handed over at the last scan
  uint64_t caller_goal_id_ = 0;        // the last id set_goal() gave
  std::vector<double> planner_ms_;
  Pose2 pose_;
  double distance_m_ = 0.0;
  double pose_err_sq_sum_ = 0.0;  // squared position error at each scan (m^2)
  int64_t pose_err_count_ = 0;
  int scan_matches_ = 0;  // scans the matcher corrected
  int scans_refused_ = 0;  // scans the matcher refused and the mapper never saw
  int refused_in_row_ = 0;
  int known_ = 0, best_known_ = 0;
  // The stall window: since stall_start_s_ every command asked the robot
  // forward, stall_asked_m_ in all, from stall_from_ (the estimate).
  double stall_start_s_ = -1.0, stall_asked_m_ = 0.0;
  Vec2 stall_from_;
  int stalls_ = 0;
  int64_t best_known_tick_ = 0;
  int64_t tick_ = 0;
  bool sensed_ = false;  // the sense stage of tick_ has run
  RunStatus status_ = RunStatus::kRunning;
};

}  // namespace hphs
