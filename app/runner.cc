#include "app/runner.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "planner/navigation.h"
#include "planner/registry.h"
#include "sim/ground_truth.h"
#include "sim/lidar.h"
#include "sim/mapper.h"
#include "sim/physics.h"
#include "sim/yaml_reader.h"

namespace hphs {

std::vector<std::string> planner_names() { return planner_registry().names(); }

void check_planner_name(const std::string& name) { planner_registry().require(name, "--planner"); }

std::unique_ptr<Planner> make_planner(const std::string& name, const RunConfig& config, const GroundTruth& truth) {
  const PlannerEntry& entry = planner_registry().require(name, "--planner");
  PlannerContext context;
  context.robot = &config.robot;
  context.lidar = &config.lidar;
  context.mapper = &config.mapper;
  context.navigation = &config.navigation;
  context.phantom = config.phantom;
  context.truth = &truth;
  std::unique_ptr<Planner> planner = entry.make(config.planners.get(name), context);
  if (!planner) throw InputError(entry.origin + ": planner '" + name + "': its factory made no planner");
  return planner;
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

namespace {

// A contact episode is "mapped" when the robot's map held an occupied cell
// at the contact point or next to it (one cell: the point lies on the
// obstacle's surface, which the mapper puts in the cell the return fell in
// or its neighbour) when the episode began.
bool contact_mapped(const OccupancyGrid& map, Vec2 point) {
  const CellIndex c = map.cell_of(point);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (map.state({c.x + dx, c.y + dy}) == CellState::kOccupied) return true;
    }
  }
  return false;
}

}  // namespace

RunResult run_exploration(const World& world, const RunConfig& config, const std::string& planner_name,
                          uint64_t seed, const std::function<void(const Progress&)>& progress,
                          const std::function<bool()>& should_stop,
                          const std::function<void(const CycleView&)>& on_cycle) {
  const auto wall_start = std::chrono::steady_clock::now();

  const double dt = 1.0 / config.sim.step_hz;
  const int64_t scan_ticks = std::llround(config.sim.step_hz / config.lidar.rate_hz);
  const int64_t max_ticks = std::llround(config.sim.max_time_s * config.sim.step_hz);
  const int64_t stuck_ticks = std::llround(config.sim.stuck_timeout_s * config.sim.step_hz);
  const int64_t coverage_ticks =
      std::max<int64_t>(1, std::llround(config.sim.coverage_period_s * config.sim.step_hz));

  Physics physics(world, config.robot, dt);
  Lidar lidar(config.lidar, seed);
  Mapper mapper(config.mapper);
  NavigationOptions nav_options = config.navigation;
  nav_options.max_speed_mps = config.robot.max_speed_mps;
  nav_options.max_yaw_rate_dps = config.robot.max_yaw_rate_dps;
  nav_options.max_accel_mps2 = config.robot.max_accel_mps2;
  nav_options.costmap.body_radius_m = config.robot.radius_m;
  Navigation nav(nav_options);
  GroundTruthOptions gt_options;
  gt_options.resolution_m = config.mapper.resolution_m;
  gt_options.band_lo_m = config.lidar.band_min_m;
  gt_options.band_hi_m = config.lidar.band_max_m;
  // A 2-D LiDAR sees its plane only: what lies wholly below or above it is
  // never on the map, and so not in what this robot could observe.
  if (config.lidar.planar()) gt_options.band_lo_m = gt_options.band_hi_m = config.lidar.mount_height_m;
  // The robot's centre gets no closer to an obstacle than navigation lets
  // it (the costmap's lethal radius, the body's radius plus a margin):
  // cells seen only from closer count for no planner.
  gt_options.robot_radius_m = std::max(config.robot.radius_m, config.navigation.costmap.lethal_radius_m);
  gt_options.body_lo_m = config.robot.ground_clearance_m;
  gt_options.body_hi_m = config.robot.height_m;
  gt_options.mapping_range_m = std::min(config.mapper.mapping_range_m, config.lidar.max_range_m);
  gt_options.sweep_rays = config.lidar.columns;
  GroundTruth truth(world, gt_options);
  // A robot that cannot move its own width has nothing to explore: say so
  // rather than report a ratio of nothing.
  const double reach_m2 = truth.reachable_cells() * gt_options.resolution_m * gt_options.resolution_m;
  if (reach_m2 < kPi * gt_options.robot_radius_m * gt_options.robot_radius_m || truth.region().empty()) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: the robot (kept %.2f m from obstacles) is wedged at the start (%.2f, %.2f): it can reach "
                  "%.2f m^2, less than its own footprint",
                  world.name.c_str(), gt_options.robot_radius_m, world.start.x, world.start.y, reach_m2);
    throw InputError(buf);
  }
  // A scene without enclosing walls has no area to complete: the flood
  // fill reached the raster's edge through a gap. Refused unless asked for.
  if (truth.leaks() && !config.sim.allow_open) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: the scene is open: its free space reaches its edge near (%.2f, %.2f), so completion would be "
                  "measured against an unbounded area; close the gap, or run it anyway with --allow-open "
                  "(sim.allow_open)",
                  world.name.c_str(), truth.leak_point().x, truth.leak_point().y);
    throw InputError(buf);
  }
  std::unique_ptr<Planner> planner = make_planner(planner_name, config, truth);
  KnownCount known_count(truth);  // the region cells the map knows, from each insert's changes

  RunResult result;
  RunSummary& s = result.summary;
  s.scene = world.name;
  s.planner = planner_name;
  s.seed = seed;
  s.gt_area_m2 = truth.region_area_m2();
  s.free_area_m2 = truth.free_area_m2();
  const double cell_area = config.mapper.resolution_m * config.mapper.resolution_m;

  // HPHS_TRACE=1 prints the planner's goals and navigation's reports.
  const bool trace = std::getenv("HPHS_TRACE") != nullptr;
  Scan scan;
  std::vector<NavEvent> events;
  std::vector<double> planner_ms;
  Pose2 pose = physics.pose();
  double distance_m = 0.0;
  int known = 0, best_known = 0;
  int64_t best_known_tick = 0;
  std::string status;

  auto record_coverage = [&](int64_t tick) {
    known = known_count.region_cells();
    double t = tick * dt;
    double completion = truth.region().empty() ? 0.0 : static_cast<double>(known) / truth.region().size();
    result.coverage.push_back({t, distance_m, known * cell_area, completion});
    if (s.t90_s < 0 && completion >= 0.90) s.t90_s = t;
    if (s.t95_s < 0 && completion >= 0.95) s.t95_s = t;
    if (s.t99_s < 0 && completion >= 0.99) s.t99_s = t;
    if (known > best_known) {
      best_known = known;
      best_known_tick = tick;
    }
    return completion;
  };

  int64_t tick = 0;
  for (;; ++tick) {
    const double t = tick * dt;
    if (tick % scan_ticks == 0) {
      pose = physics.pose();
      lidar.scan(physics, pose, &scan);
      mapper.insert(scan);
      known_count.apply(mapper.last_changes());
      nav.map_updated(mapper.grid(), mapper.last_changes());
      result.trajectory.push_back({t, pose.x, pose.y, pose.yaw});

      PlannerInput in;
      in.map = &mapper.grid();
      in.costmap = &nav.costmap();
      in.pose = pose;
      in.scan = &scan;
      in.time_s = t;
      in.navigating = nav.active();
      in.events.swap(events);
      events.clear();
      in.dirty_lo = mapper.last_lo();
      in.dirty_hi = mapper.last_hi();
      in.changes = &mapper.last_changes();
      auto p0 = std::chrono::steady_clock::now();
      PlannerDecision decision = planner->plan(in);
      planner_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - p0).count());
      ++s.planner_cycles;
      const bool done = decision.kind == PlannerDecision::Kind::kDone;
      if (trace) {
        for (const NavEvent& e : in.events) {
          std::fprintf(stderr, "t=%.1f nav %s (%.2f, %.2f)\n", t,
                       e.kind == NavEvent::Kind::kReached ? "reached" : "unreachable", e.goal.x, e.goal.y);
        }
        if (decision.kind == PlannerDecision::Kind::kGoal) {
          std::fprintf(stderr, "t=%.1f goal (%.2f, %.2f) from (%.2f, %.2f)\n", t, decision.goal.x,
                       decision.goal.y, pose.x, pose.y);
        }
      }
      if (decision.kind == PlannerDecision::Kind::kGoal) nav.set_goal(decision.goal, decision.look);
      if (on_cycle) {
        PlannerDebug dbg = planner->debug();
        CycleView view;
        view.t = t;
        view.map = &mapper.grid();
        view.pose = pose;
        view.scan = &scan;
        view.debug = &dbg;
        view.trajectory = &result.trajectory;
        view.completion = result.coverage.empty() ? 0.0 : result.coverage.back().completion;
        view.distance_m = distance_m;
        view.decision = done ? "done" : (decision.kind == PlannerDecision::Kind::kGoal ? "go" : "keep");
        on_cycle(view);
      }
      if (done) {
        status = "complete";
        break;
      }
    }
    if (tick % coverage_ticks == 0) {
      double completion = record_coverage(tick);
      if (progress && tick % config.sim.step_hz == 0) progress({t, completion, distance_m});
    }
    if (tick >= max_ticks) {
      status = "timeout";
      break;
    }
    if (tick - best_known_tick >= stuck_ticks) {
      status = "stuck";
      break;
    }
    if (should_stop && tick % config.sim.step_hz == 0 && should_stop()) {
      status = "interrupted";
      break;
    }
    Pose2 before = physics.pose();
    DriveCommand cmd = nav.update(before, t, &events);
    physics.step(cmd.v_mps, cmd.w_radps);
    for (const Vec2& contact : physics.episodes_begun()) {
      const bool mapped = contact_mapped(mapper.grid(), contact);
      (mapped ? s.collisions_mapped : s.collisions_unmapped)++;
      if (trace) {
        std::fprintf(stderr, "t=%.2f contact %s at (%.2f, %.2f), robot (%.2f, %.2f) v %.2f\n", t,
                     mapped ? "mapped" : "unmapped", contact.x, contact.y, physics.pose().x, physics.pose().y,
                     physics.speed_mps());
      }
    }
    Pose2 after = physics.pose();
    distance_m += distance(before.position(), after.position());
  }

  // Final figures at the moment the run ended.
  s.status = status;
  s.sim_time_s = tick * dt;
  double completion = record_coverage(tick);
  s.distance_m = distance_m;
  s.completion = completion;
  s.completion_free =
      truth.free_region().empty() ? 0.0 : static_cast<double>(known_count.free_region_cells()) / truth.free_region().size();
  s.explored_area_m2 = known * cell_area;
  s.exploration_rate_m2_per_m = distance_m > 0 ? s.explored_area_m2 / distance_m : 0.0;
  s.collisions = physics.collisions();
  result.map = mapper.grid();
  for (const CellIndex& c : truth.free_region()) {
    if (!truth.occupied(c) && !truth.in_region(c)) result.never_observable.push_back(c);
  }
  result.last_debug = planner->debug();

  RunTiming& tm = result.timing;
  tm.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  tm.real_time_factor = tm.wall_s > 0 ? s.sim_time_s / tm.wall_s : 0.0;
  if (!planner_ms.empty()) {
    double sum = 0;
    for (double v : planner_ms) sum += v;
    tm.planner_ms_mean = sum / planner_ms.size();
    std::vector<double> sorted = planner_ms;
    size_t k = std::min(sorted.size() - 1, static_cast<size_t>(std::ceil(0.99 * sorted.size())) - 1);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
    tm.planner_ms_p99 = sorted[k];
  }
  tm.peak_rss_mb = peak_rss_mb();
  return result;
}

}  // namespace hphs
