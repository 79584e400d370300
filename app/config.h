// Every option of a run, with defaults in code, loaded from YAML in one
// place and validated once. configs/default.yaml lists them all.
#pragma once

#include <string>
#include <vector>

#include "planner/common/frontier_rules.h"
#include "planner/navigation/navigation.h"
#include "planner/common/registry.h"
#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/odometry.h"
#include "sim/mapping/scan_matcher.h"
#include "sim/truth/sensor_faults.h"
#include "sim/truth/physics.h"
#include "sim/truth/world.h"

namespace YAML {
class Node;
}

namespace hphs {

struct SimOptions {
  int step_hz = 50;              // fixed physics step; time is counted in ticks
  double max_time_s = 1800.0;    // simulated-time limit: status "timeout"
  // Evaluation watchdog: no gain of known explorable area (ground truth) for
  // this long ends the run with status "stuck". Planners never see it.
  double stuck_timeout_s = 240.0;
  double coverage_period_s = 0.5;  // completion sampling for coverage.csv and t90..t99
  // A scene whose free space reaches the edge of its raster (no enclosing
  // walls) is refused, naming the gap, unless this is set (--allow-open):
  // its completion would be measured against an unbounded area.
  bool allow_open = false;
};

// Imperfect localisation, opt-in (the paper's setting is perfect
// localisation). With odometry on, the robot's pose estimate (wheel
// odometry with drift, sim/truth/odometry.h) is what the mapper, the planners
// and navigation see; physics, ground truth and the metrics keep the true
// pose. Scan matching (sim/mapping/scan_matcher.h) corrects the estimate against
// the robot's own map at every scan; it needs odometry on.
struct OdometryConfig {
  bool enabled = false;
  OdometryOptions model;  // AMCL's four alphas
};
struct ScanMatchingConfig {
  bool enabled = false;
  ScanMatcherOptions matcher;  // its max_range_m follows mapper.mapping_range_m
  // Refused scans in a row left out of the map; the next is mapped at the
  // prediction. 0: every refused scan is mapped at the prediction.
  int max_refused_scans = 10;
  // The matcher's own map, this fine (m), of the same scans at the same
  // poses: the search runs on the robot's map, the Gauss-Newton refinement
  // on this one (Hector SLAM's coarse to fine; Cartographer matches on 5 cm
  // submaps apart from the map it publishes). On the 0.1 m map alone the
  // match of a scan against a map drawn from the true poses was off by
  // 0.7 to 2.3 cm and 0.06 to 0.25 deg on average (the paper scenes),
  // refined on a 0.05 m map by 0.1 to 0.6 cm and 0.004 to 0.044 deg: a
  // bias that each new room inherits.
  // 0: refine on the robot's map.
  double refine_resolution_m = 0.05;
};

struct RunConfig {
  SimOptions sim;
  RobotOptions robot;
  LidarOptions lidar;
  MapperOptions mapper;
  NavigationOptions navigation;
  OdometryConfig odometry;
  ScanMatchingConfig scan_matching;
  SensorFaultOptions sensor_faults;  // applied to every scan, opt-in
  // The shared phantom-frontier rule (planner/common/frontier_rules.h),
  // given to every planner.
  PhantomOptions phantom;
  // Each planner's options, built in or from a plugin, under its registered
  // name (a config file's top-level section of that name): the defaults in
  // code until a file or code changes them. Typed access:
  //   config.options<HphsOptions>("hphs").tau1 = 2.0;
  PlannerOptionsSet planners;

  template <class Options>
  Options& options(const std::string& planner) {
    return planners.as<Options>(planner);
  }
  template <class Options>
  const Options& options(const std::string& planner) const {
    return planners.as<Options>(planner);
  }
};

// Applies the keys of a YAML config file on top of *config (absent keys keep
// their value). Throws InputError naming file, line and key. With
// `validate` false the cross-option checks are left to the caller (who
// derives the robot-dependent values first, app/derived_params.h).
void apply_config_file(const std::string& path, RunConfig* config, bool validate = true);

// Every option of `config` with its value, in the layout of a config file
// (each section's keys in its reader's order): what config_used.yaml lists.
YAML::Node record_config(const RunConfig& config);

// Cross-option checks (contradictions such as a LiDAR rate that does not
// divide the step rate, a speed Box2D cannot integrate). Throws InputError
// naming `source`.
void validate_config(const RunConfig& config, const std::string& source);

// What a run's grids cost per map cell: the log-odds map and the mapper's
// stamps (8 B), the costmap (6 B), the ground truth (3 B), a planner's and
// navigation's search buffers (about 12 B each) and slack.
constexpr double kBytesPerCell = 48.0;
// The most memory a run may plan for, so a batch at --jobs 2 fits a
// laptop: larger scenes are refused before they start.
constexpr double kMaxRunMemoryBytes = 2.0e9;
double estimated_memory_bytes(const World& world, const RunConfig& config);

// The world against the run's config, before the run: the grids' memory,
// and the robot's body clear of every obstacle it can hit at the start.
// Throws InputError naming `world_source`.
void validate_scene(const World& world, const RunConfig& config, const std::string& world_source);

}  // namespace hphs
