#include "app/config.h"

#include <cmath>
#include <cstdio>

#include "sim/core/yaml_reader.h"

namespace hphs {

namespace {

// Durations: at most one simulated day (the trajectory and coverage
// records grow with it; 86400 s at 10 Hz is under 30 MB).
const Range kTimeRange{0.0, 86400.0, true};
// Sensor and mapping ranges: the longest-range LiDARs reach about 300 m.
const Range kRangeRange{0.0, 300.0, true};

void read_sim(MapReader r, SimOptions* o) {
  r.get("step_hz", &o->step_hz, Range::closed(1, 1000));
  r.get("max_time_s", &o->max_time_s, kTimeRange);
  r.get("stuck_timeout_s", &o->stuck_timeout_s, kTimeRange);
  r.get("coverage_period_s", &o->coverage_period_s, Range{0.0, 3600.0, true});
  r.get("allow_open", &o->allow_open);
  r.finish();
}

void read_robot(MapReader r, RobotOptions* o) {
  r.get("radius_m", &o->radius_m, Range::closed(0.05, 2.0));
  r.get("ground_clearance_m", &o->ground_clearance_m, Range::closed(0.0, 2.0));
  r.get("bumper", &o->bumper);
  r.get("stall_window_s", &o->stall_window_s, Range::closed(0.0, 60.0));
  r.get("height_m", &o->height_m, Range{0.0, 5.0, true});
  r.get("max_speed_mps", &o->max_speed_mps, Range{0.0, 10.0, true});
  r.get("max_yaw_rate_dps", &o->max_yaw_rate_dps, Range{0.0, 1800.0, true});
  r.get("max_accel_mps2", &o->max_accel_mps2, Range{0.0, 50.0, true});
  r.get("max_yaw_accel_dps2", &o->max_yaw_accel_dps2, Range{0.0, 36000.0, true});
  r.finish();
  if (o->height_m <= o->ground_clearance_m) r.fail("height_m", "must exceed ground_clearance_m");
}

void read_lidar(MapReader r, LidarOptions* o) {
  r.get("channels", &o->channels, Range::closed(1, 128));
  r.get("min_elevation_deg", &o->min_elevation_deg, Range::closed(-89, 89));
  r.get("max_elevation_deg", &o->max_elevation_deg, Range::closed(-89, 89));
  r.get("mount_height_m", &o->mount_height_m, Range{0.0, 5.0, true});
  r.get("columns", &o->columns, Range::closed(3, 7200));
  r.get("rate_hz", &o->rate_hz, Range{0.0, 100.0, true});
  r.get("min_range_m", &o->min_range_m, Range::closed(0.0, 10.0));
  r.get("max_range_m", &o->max_range_m, kRangeRange);
  r.get("noise_sigma_m", &o->noise_sigma_m, Range::closed(0.0, 1.0));
  r.get("band_min_m", &o->band_min_m, Range::closed(0.0, 5.0));
  r.get("band_max_m", &o->band_max_m, Range{0.0, 10.0, true});
  r.finish();
  if (o->max_elevation_deg < o->min_elevation_deg) {
    r.fail("max_elevation_deg", "must be >= min_elevation_deg");
  }
  if (o->max_range_m <= o->min_range_m) r.fail("max_range_m", "must exceed min_range_m");
  if (o->band_max_m <= o->band_min_m) r.fail("band_max_m", "must exceed band_min_m");
  // A 2-D LiDAR scans one plane: its elevation is not a range to spread over.
  if (o->channels == 1 && o->min_elevation_deg != o->max_elevation_deg) {
    r.fail(r.has("max_elevation_deg") ? "max_elevation_deg" : "channels",
           "a 1-channel (2-D) LiDAR scans one plane: min_elevation_deg and max_elevation_deg must be equal");
  }
}

void read_mapper(MapReader r, MapperOptions* o) {
  const Range prob{0.0, 1.0, true};
  r.get("resolution_m", &o->resolution_m, Range::closed(0.02, 1.0));
  r.get("hit_prob", &o->hit_prob, prob);
  r.get("miss_prob", &o->miss_prob, prob);
  r.get("min_prob", &o->min_prob, prob);
  r.get("max_prob", &o->max_prob, prob);
  r.get("free_prob", &o->free_prob, prob);
  r.get("occupied_prob", &o->occupied_prob, prob);
  r.get("mapping_range_m", &o->mapping_range_m, kRangeRange);
  r.finish();
  if (o->hit_prob <= 0.5) r.fail("hit_prob", "must be > 0.5 (a return raises occupancy)");
  if (o->miss_prob >= 0.5) r.fail("miss_prob", "must be < 0.5 (a pass-through lowers occupancy)");
  if (o->max_prob >= 1.0 || o->min_prob >= o->max_prob) r.fail("max_prob", "need min_prob < max_prob < 1");
  if (o->free_prob >= o->occupied_prob) r.fail("free_prob", "must be below occupied_prob");
}

void read_costmap(MapReader r, CostmapOptions* o) {
  r.get("lethal_radius_m", &o->lethal_radius_m, Range{0.0, 5.0, true});
  r.get("soft_radius_m", &o->soft_radius_m, Range{0.0, 10.0, true});
  r.get("soft_cost", &o->soft_cost, Range::closed(0.0, 1000.0));
  r.get("unknown_cost", &o->unknown_cost, Range::closed(0.0, 1000.0));
  r.get("escape_radius_m", &o->escape_radius_m, Range::closed(0.0, 10.0));
  r.finish();
  if (o->soft_radius_m < o->lethal_radius_m) r.fail("soft_radius_m", "must be >= lethal_radius_m");
}

void read_navigation(MapReader r, NavigationOptions* o) {
  if (r.has("costmap")) read_costmap(r.child_map("costmap"), &o->costmap);
  r.get("lookahead_m", &o->lookahead_m, Range{0.0, 20.0, true});
  r.get("goal_tolerance_m", &o->goal_tolerance_m, Range{0.0, 10.0, true});
  r.get("goal_snap_radius_m", &o->goal_snap_radius_m, Range::closed(0.0, 10.0));
  r.get("replan_period_s", &o->replan_period_s, Range{0.0, 3600.0, true});
  r.get("periodic_replan", &o->periodic_replan);
  r.get("rotate_in_place_deg", &o->rotate_in_place_deg, Range::closed(1, 180));
  r.get("stuck_window_s", &o->stuck_window_s, Range{0.0, 3600.0, true});
  r.get("stuck_distance_m", &o->stuck_distance_m, Range{0.0, 10.0, true});
  r.get("recovery_backoff_s", &o->recovery_backoff_s, Range::closed(0.0, 60.0));
  r.get("recovery_speed_mps", &o->recovery_speed_mps, Range{0.0, 10.0, true});
  r.get("recovery_turn_s", &o->recovery_turn_s, Range::closed(0.0, 60.0));
  r.get("max_recoveries", &o->max_recoveries, Range::closed(0, 100));
  r.get("progress_timeout_s", &o->progress_timeout_s, kTimeRange);
  r.get("progress_distance_m", &o->progress_distance_m, Range::closed(0.0, 100.0));
  r.get("safety_margin_m", &o->safety_margin_m, Range::closed(0.0, 2.0));
  r.get("tight_margin_m", &o->tight_margin_m, Range::closed(0.0, 2.0));
  r.get("arc_check_s", &o->arc_check_s, Range::closed(0.0, 10.0));
  r.get("slow_clearance_m", &o->slow_clearance_m, Range::closed(0.0, 10.0));
  r.get("min_speed_mps", &o->min_speed_mps, Range{0.0, 10.0, true});
  r.get("regulated_radius_m", &o->regulated_radius_m, Range::closed(0.0, 100.0));
  r.get("view_point_range_m", &o->view_point_range_m, Range::closed(0.0, 300.0));
  r.get("view_point_slack_m", &o->view_point_slack_m, Range::closed(0.0, 100.0));
  r.finish();
}

void read_odometry(MapReader r, OdometryConfig* o) {
  r.get("enabled", &o->enabled);
  const Range alpha = Range::closed(0.0, 10.0);
  r.get("alpha1", &o->model.alpha1, alpha);
  r.get("alpha2", &o->model.alpha2, alpha);
  r.get("alpha3", &o->model.alpha3, alpha);
  r.get("alpha4", &o->model.alpha4, alpha);
  r.finish();
}

void read_scan_matching(MapReader r, ScanMatchingConfig* o) {
  ScanMatcherOptions& m = o->matcher;
  r.get("enabled", &o->enabled);
  r.get("linear_window_m", &m.linear_window_m, Range::closed(0.0, 5.0));
  r.get("angular_window_deg", &m.angular_window_deg, Range::closed(0.0, 180.0));
  r.get("window_sigmas", &m.window_sigmas, Range::closed(0.0, 10.0));
  r.get("max_linear_window_m", &m.max_linear_window_m, Range::closed(0.0, 5.0));
  r.get("max_angular_window_deg", &m.max_angular_window_deg, Range::closed(0.0, 180.0));
  r.get("angular_step_deg", &m.angular_step_deg, Range{0.0, 45.0, true});
  r.get("refine_iterations", &m.refine_iterations, Range::closed(0, 100));
  r.get("min_returns", &m.min_returns, Range::closed(1, 100000));
  r.get("min_score", &m.min_score, Range::closed(0.0, 1.0));
  r.get("prior_weight", &m.prior_weight, Range::closed(0.0, 100.0));
  r.get("max_refused_scans", &o->max_refused_scans, Range::closed(0, 1000));
  r.get("refine_resolution_m", &o->refine_resolution_m, Range::closed(0.0, 1.0));
  r.finish();
}

void read_sensor_faults(MapReader r, SensorFaultOptions* o) {
  r.get("angular_noise_deg", &o->angular_noise_deg, Range::closed(0.0, 10.0));
  r.get("dropout_fraction", &o->dropout_fraction, Range::closed(0.0, 1.0));
  r.get("spurious_fraction", &o->spurious_fraction, Range::closed(0.0, 1.0));
  r.get("spurious_min_m", &o->spurious_min_m, Range::closed(0.0, 10.0));
  r.finish();
}

// Every section of a run's config, through one reader: a file's (keys it
// names) or a recorder's (every key with its value, record_config()).
void read_config(MapReader r, RunConfig* c) {
  if (r.has("sim")) read_sim(r.child_map("sim"), &c->sim);
  if (r.has("robot")) read_robot(r.child_map("robot"), &c->robot);
  if (r.has("lidar")) read_lidar(r.child_map("lidar"), &c->lidar);
  if (r.has("mapper")) read_mapper(r.child_map("mapper"), &c->mapper);
  if (r.has("navigation")) read_navigation(r.child_map("navigation"), &c->navigation);
  if (r.has("odometry")) read_odometry(r.child_map("odometry"), &c->odometry);
  if (r.has("scan_matching")) read_scan_matching(r.child_map("scan_matching"), &c->scan_matching);
  if (r.has("sensor_faults")) read_sensor_faults(r.child_map("sensor_faults"), &c->sensor_faults);
  if (r.has("frontier_rules")) {
    MapReader f = r.child_map("frontier_rules");
    f.get("phantom", &c->phantom.enabled);
    f.get("view_range_m", &c->phantom.view_range_m, kRangeRange);
    f.get("rays", &c->phantom.rays, Range::closed(8, 7200));
    f.get("epoch_move_m", &c->phantom.epoch_move_m, Range{0.0, 100.0, true});
    f.get("views", &c->phantom.views, Range::closed(1, 255));
    f.finish();
  }
  // Each planner's section, read by its registration (planner/common/registry.h).
  for (const PlannerEntry* e : planner_registry().entries()) {
    if (!r.has(e->name)) continue;
    MapReader section = r.child_map(e->name);
    e->read(section, &c->planners.get(e->name));
  }
  r.finish();
}

}  // namespace

void apply_config_file(const std::string& path, RunConfig* c, bool validate) {
  read_config(MapReader(load_yaml_file(path), path, ""), c);
  if (validate) validate_config(*c, path);
}

YAML::Node record_config(const RunConfig& config) {
  YAML::Node root(YAML::NodeType::Map);
  RunConfig copy = config;  // the readers want their values writable; a recorder leaves them as they are
  read_config(MapReader::recorder(root), &copy);
  return root;
}

void validate_config(const RunConfig& c, const std::string& source) {
  double ticks = c.sim.step_hz / c.lidar.rate_hz;
  if (ticks < 1.0 || std::fabs(ticks - std::round(ticks)) > 1e-9) {
    throw InputError(source + ": key 'lidar.rate_hz': " + std::to_string(c.lidar.rate_hz) +
                     " Hz must divide sim.step_hz (" + std::to_string(c.sim.step_hz) + " Hz)");
  }
  if (c.lidar.planar()) {
    // A 2-D LiDAR sees its plane only: what lies below or above it is
    // invisible whatever the band, as on the real robot (contacts with it
    // count as collisions_unmapped). The band must hold the plane.
    if (c.lidar.mount_height_m < c.lidar.band_min_m - 1e-9 || c.lidar.mount_height_m > c.lidar.band_max_m + 1e-9) {
      throw InputError(source + ": key 'lidar.mount_height_m': a 2-D LiDAR's plane (" +
                       std::to_string(c.lidar.mount_height_m) + " m) must lie inside the mapping band [" +
                       std::to_string(c.lidar.band_min_m) + ", " + std::to_string(c.lidar.band_max_m) + "] m");
    }
  } else if (c.robot.height_m > c.lidar.band_max_m + 1e-9 ||
             c.robot.ground_clearance_m < c.lidar.band_min_m - 1e-9) {
    throw InputError(source + ": key 'robot.height_m': the robot's body [" +
                     std::to_string(c.robot.ground_clearance_m) + ", " +
                     std::to_string(c.robot.height_m) +
                     "] m must lie inside the LiDAR mapping band, or it could hit what it cannot map");
  }
  if (c.navigation.costmap.lethal_radius_m < c.robot.radius_m) {
    throw InputError(source + ": key 'navigation.costmap.lethal_radius_m': must be >= robot.radius_m");
  }
  // Box2D moves a body at most b2_maxTranslation (2 m) and b2_maxRotation
  // (90 deg) per step; half of each keeps the solver well inside them.
  if (c.robot.max_speed_mps / c.sim.step_hz > 1.0) {
    throw InputError(source + ": key 'robot.max_speed_mps': " + std::to_string(c.robot.max_speed_mps) +
                     " m/s moves the robot more than 1 m per physics step at sim.step_hz " +
                     std::to_string(c.sim.step_hz) + "; raise sim.step_hz or lower the speed");
  }
  if (c.robot.max_yaw_rate_dps / c.sim.step_hz > 45.0) {
    throw InputError(source + ": key 'robot.max_yaw_rate_dps': turns the robot more than 45 deg per physics step at "
                     "sim.step_hz " + std::to_string(c.sim.step_hz));
  }
  if (c.sim.coverage_period_s * c.sim.step_hz < 1.0 - 1e-9) {
    throw InputError(source + ": key 'sim.coverage_period_s': shorter than one physics step");
  }
  if (c.mapper.mapping_range_m > c.lidar.max_range_m + 1e-9) {
    throw InputError(source + ": key 'mapper.mapping_range_m': " + std::to_string(c.mapper.mapping_range_m) +
                     " m exceeds the LiDAR's max_range_m (" + std::to_string(c.lidar.max_range_m) +
                     " m): space beyond the sensor's reach would be mapped free");
  }
  if (c.scan_matching.enabled && !c.odometry.enabled) {
    throw InputError(source + ": key 'scan_matching.enabled': scan matching corrects odometry drift; it needs "
                     "odometry.enabled (with perfect localisation there is nothing to correct)");
  }
  if (c.scan_matching.enabled && c.scan_matching.refine_resolution_m >= c.mapper.resolution_m) {
    throw InputError(source + ": key 'scan_matching.refine_resolution_m': " +
                     std::to_string(c.scan_matching.refine_resolution_m) + " m is not finer than mapper.resolution_m (" +
                     std::to_string(c.mapper.resolution_m) + " m); 0 refines on the robot's map");
  }
  // The costmap stores squared cell distances in 16 bits.
  if (c.navigation.costmap.soft_radius_m / c.mapper.resolution_m > 250.0) {
    throw InputError(source + ": key 'navigation.costmap.soft_radius_m': more than 250 map cells (" +
                     std::to_string(c.mapper.resolution_m) + " m each)");
  }
}

double estimated_memory_bytes(const World& world, const RunConfig& c) {
  const Box2 b = world.bounds();
  // The map window holds the scene plus every ray's end (mapping range)
  // and the grid's growth margin (64 cells a side).
  const double margin = 2.0 * (c.mapper.mapping_range_m + 64.0 * c.mapper.resolution_m) + 2.0;
  const double cells = (b.max_x - b.min_x + margin) * (b.max_y - b.min_y + margin) /
                       (c.mapper.resolution_m * c.mapper.resolution_m);
  return cells * kBytesPerCell;
}

void validate_scene(const World& world, const RunConfig& c, const std::string& world_source) {
  const double bytes = estimated_memory_bytes(world, c);
  if (bytes > kMaxRunMemoryBytes) {
    char msg[320];
    const Box2 b = world.bounds();
    std::snprintf(msg, sizeof msg,
                  ": the scene (%.0f x %.0f m at %.3f m cells, mapping range %.0f m) needs about %.1f GB for its "
                  "grids, more than the %.0f GB a run may use; use coarser mapper.resolution_m or a smaller scene",
                  b.max_x - b.min_x, b.max_y - b.min_y, c.mapper.resolution_m, c.mapper.mapping_range_m, bytes / 1e9,
                  kMaxRunMemoryBytes / 1e9);
    throw InputError(world_source + msg);
  }
  // The robot's body must fit where it starts.
  const Pose2& s = world.start;
  for (const Primitive& p : world.primitives) {
    if (!p.overlaps_height(c.robot.ground_clearance_m, c.robot.height_m)) continue;
    const double d = p.distance_to(s.position());
    if (d < c.robot.radius_m) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    ": key 'start': the robot's body (radius %.3f m) at (%.3f, %.3f) overlaps primitive '%s' "
                    "(%.3f m away); move the start (--start x,y[,yaw])",
                    c.robot.radius_m, s.x, s.y, p.name.c_str(), d);
      throw InputError(world_source + msg);
    }
  }
}

}  // namespace hphs
