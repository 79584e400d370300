// The closed loop: physics, LiDAR, mapper, planner and navigation wired
// together over fixed ticks, measured against ground truth. Knows which
// planner runs only through make_planner().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/config.h"
#include "planner/common/planner.h"
#include "sim/truth/ground_truth.h"
#include "sim/core/occupancy_grid.h"
#include "sim/truth/world.h"

namespace hphs {

// The run's status: how it ended, or kRunning.
enum class RunStatus { kRunning, kComplete, kTimeout, kStuck, kInterrupted, kFailed };
// The text summary.json uses: "running", "complete", "timeout", "stuck",
// "interrupted", "failed".
const char* status_name(RunStatus status);

// Names accepted by --planner: the registry's (planner/common/registry.h).
std::vector<std::string> planner_names();
// Throws InputError for an unknown name.
void check_planner_name(const std::string& name);
// The registered factory, given the run's robot, sensor, mapper and
// navigation and the shared phantom rule. The oracle alone reads `truth`;
// every other planner sees only what the robot senses.
std::unique_ptr<Planner> make_planner(const std::string& name, const RunConfig& config, const GroundTruth& truth);

// The process's peak resident memory so far (MB).
double peak_rss_mb();

struct TrajectoryRow {
  double t, x, y, yaw;
};
struct CoverageRow {
  double t, distance_m, explored_m2, completion;
};

// Deterministic results: same world, config, planner and seed give the
// same values bit for bit.
struct RunSummary {
  std::string scene, planner;
  RunStatus status = RunStatus::kRunning;  // how the run ended (summary.json writes status_name)
  std::string robot = "paper";         // the robot preset's name (app/robot_profile.h)
  uint64_t seed = 0;
  // gt_area_m2 and completion: against the observable region (what a robot
  // of this size and sensor could ever map, sim/truth/ground_truth.h);
  // free_area_m2 and completion_free: against all free space connected to
  // the start (the old reference).
  double sim_time_s = 0, distance_m = 0, explored_area_m2 = 0, gt_area_m2 = 0, completion = 0;
  double free_area_m2 = 0, completion_free = 0;
  double exploration_rate_m2_per_m = 0;
  double t90_s = -1, t95_s = -1, t99_s = -1;  // -1: never reached
  // The distance driven when completion first reached 0.99 (-1: never): a
  // distance at equal completion, whatever a planner does after it (the
  // oracle stops there; the frontier planners go on to their own end).
  double d99_m = -1;
  int collisions = 0;           // contact episodes (Physics::collisions())
  int collisions_mapped = 0;    // ... that began where the map held an obstacle already
  int collisions_unmapped = 0;  // ... at an obstacle the map did not show (a blind spot)
  int planner_cycles = 0;
  // Localisation and map quality, against the true pose and the ground
  // truth (0 errors with perfect localisation, the default):
  double final_pose_error_m = 0, final_heading_error_deg = 0;
  double rms_position_error_m = 0;  // over the scans, estimate vs truth
  // Occupied map cells within 0.2 m of a true surface; free map cells
  // truly free (GroundTruth::map_accuracy()).
  double map_occupied_accuracy = 1, map_free_accuracy = 1;
  int scan_matches = 0;  // scans the scan matcher corrected
  int scans_refused = 0;  // scans it refused, left out of the map
  int stalls = 0;  // stalls the drive felt, each marked in the map (robot.stall_window_s)
};

// Wall-clock figures: vary between runs.
struct RunTiming {
  double wall_s = 0, real_time_factor = 0, planner_ms_mean = 0, planner_ms_p99 = 0;
  double peak_rss_mb = 0;
  double render_ms = 0;  // map.png, measured when the outputs are written
};

struct RunResult {
  RunSummary summary;
  RunTiming timing;
  std::vector<TrajectoryRow> trajectory;
  std::vector<CoverageRow> coverage;
  OccupancyGrid map;
  PlannerDebug last_debug;
  // Free cells connected to the start outside the observable region (no
  // pose of the robot maps them); map.png shades them.
  std::vector<CellIndex> never_observable;
};

struct Progress {
  double t, completion, distance_m;
};

// What a planner cycle decided, as the debug dump shows it: a new goal, the
// current one kept, or exploration done.
enum class CycleDecision { kGo, kKeep, kDone };
const char* decision_name(CycleDecision decision);  // "go", "keep", "done"

// What the loop shows an observer after each planner cycle (for videos).
struct CycleView {
  double t = 0;
  const OccupancyGrid* map = nullptr;
  Pose2 pose;
  const Scan* scan = nullptr;
  const PlannerDebug* debug = nullptr;
  const std::vector<TrajectoryRow>* trajectory = nullptr;
  double completion = 0, distance_m = 0;
  CycleDecision decision = CycleDecision::kKeep;
  RunStatus status = RunStatus::kRunning;  // the run's end, on the view a recorder draws last
};

// Runs one exploration. `progress` (optional) is called about once per
// simulated second; `should_stop` (optional) ends the run early with
// status "interrupted" when it returns true.
// `on_cycle` (optional) is called after every planner cycle.
RunResult run_exploration(const World& world, const RunConfig& config, const std::string& planner,
                          uint64_t seed, const std::function<void(const Progress&)>& progress = {},
                          const std::function<bool()>& should_stop = {},
                          const std::function<void(const CycleView&)>& on_cycle = {});

}  // namespace hphs
