#include "app/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim/core/yaml_reader.h"

namespace hphs {

const char* status_name(RunStatus status) {
  switch (status) {
    case RunStatus::kRunning: return "running";
    case RunStatus::kComplete: return "complete";
    case RunStatus::kTimeout: return "timeout";
    case RunStatus::kStuck: return "stuck";
    case RunStatus::kInterrupted: return "interrupted";
    case RunStatus::kFailed: return "failed";
  }
  return "failed";
}

const char* decision_name(CycleDecision decision) {
  switch (decision) {
    case CycleDecision::kGo: return "go";
    case CycleDecision::kKeep: return "keep";
    case CycleDecision::kDone: return "done";
  }
  return "keep";
}

namespace {

NavigationOptions navigation_options(const RunConfig& config) {
  NavigationOptions o = config.navigation;
  o.max_speed_mps = config.robot.max_speed_mps;
  o.max_yaw_rate_dps = config.robot.max_yaw_rate_dps;
  o.max_accel_mps2 = config.robot.max_accel_mps2;
  o.max_yaw_accel_dps2 = config.robot.max_yaw_accel_dps2;
  o.costmap.body_radius_m = config.robot.radius_m;
  return o;
}

GroundTruthOptions ground_truth_options(const RunConfig& config) {
  GroundTruthOptions o;
  o.resolution_m = config.mapper.resolution_m;
  o.band_lo_m = config.lidar.band_min_m;
  o.band_hi_m = config.lidar.band_max_m;
  // A 2-D LiDAR sees its plane only: what lies wholly below or above it is
  // never on the map, and so not in what this robot could observe.
  if (config.lidar.planar()) o.band_lo_m = o.band_hi_m = config.lidar.mount_height_m;
  // The robot's centre gets no closer to an obstacle than navigation lets
  // it (the costmap's lethal radius, the body's radius plus a margin):
  // cells seen only from closer count for no planner.
  o.robot_radius_m = std::max(config.robot.radius_m, config.navigation.costmap.lethal_radius_m);
  o.body_lo_m = config.robot.ground_clearance_m;
  o.body_hi_m = config.robot.height_m;
  o.mapping_range_m = std::min(config.mapper.mapping_range_m, config.lidar.max_range_m);
  o.sweep_rays = config.lidar.columns;
  return o;
}

// Half the front arc a stall marks (Session::feel_stall): 60 deg.
constexpr double kStallArcHalfRad = kPi / 3.0;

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

Session::Session(const World& world, const RunConfig& config, const std::string& planner_name, uint64_t seed,
                 SessionHooks hooks)
    : world_(world),
      config_(config),
      seed_(seed),
      hooks_(std::move(hooks)),
      wall_start_(std::chrono::steady_clock::now()),
      dt_(1.0 / config_.sim.step_hz),
      scan_ticks_(std::llround(config_.sim.step_hz / config_.lidar.rate_hz)),
      max_ticks_(std::llround(config_.sim.max_time_s * config_.sim.step_hz)),
      stuck_ticks_(std::llround(config_.sim.stuck_timeout_s * config_.sim.step_hz)),
      coverage_ticks_(std::max<int64_t>(1, std::llround(config_.sim.coverage_period_s * config_.sim.step_hz))),
      cell_area_(config_.mapper.resolution_m * config_.mapper.resolution_m),
      // HPHS_TRACE=1 prints the planner's goals and navigation's reports.
      trace_(std::getenv("HPHS_TRACE") != nullptr),
      physics_(world_, config_.robot, dt_),
      lidar_(config_.lidar, seed),
      faults_(config_.sensor_faults, seed),
      localised_(config_.odometry.enabled),
      odometry_(config_.odometry.model, seed, physics_.pose()),
      mapper_(config_.mapper),
      nav_(navigation_options(config_)),
      truth_(world_, ground_truth_options(config_)) {
  if (localised_ && config_.scan_matching.enabled && config_.scan_matching.refine_resolution_m > 0) {
    MapperOptions fine = config_.mapper;
    fine.resolution_m = config_.scan_matching.refine_resolution_m;
    refine_map_.emplace(fine);
  }
  const GroundTruthOptions gt = ground_truth_options(config_);
  // A robot that cannot move its own width has nothing to explore: say so
  // rather than report a ratio of nothing.
  const double reach_m2 = truth_.reachable_cells() * gt.resolution_m * gt.resolution_m;
  if (reach_m2 < kPi * gt.robot_radius_m * gt.robot_radius_m || truth_.region().empty()) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: the robot (kept %.2f m from obstacles) is wedged at the start (%.2f, %.2f): it can reach "
                  "%.2f m^2, less than its own footprint",
                  world_.name.c_str(), gt.robot_radius_m, world_.start.x, world_.start.y, reach_m2);
    throw InputError(buf);
  }
  // A scene without enclosing walls has no area to complete: the flood
  // fill reached the raster's edge through a gap. Refused unless asked for.
  if (truth_.leaks() && !config_.sim.allow_open) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: the scene is open: its free space reaches its edge near (%.2f, %.2f), so completion would be "
                  "measured against an unbounded area; close the gap, or run it anyway with --allow-open "
                  "(sim.allow_open)",
                  world_.name.c_str(), truth_.leak_point().x, truth_.leak_point().y);
    throw InputError(buf);
  }
  if (!planner_name.empty()) planner_ = make_planner(planner_name, config_, truth_);

  RunSummary& s = result_.summary;
  s.scene = world_.name;
  s.planner = planner_name;
  s.seed = seed_;
  s.gt_area_m2 = truth_.region_area_m2();
  s.free_area_m2 = truth_.free_area_m2();
  pose_ = physics_.pose();
}

Session::~Session() = default;

int Session::known_cells() const { return known_count_.region_cells(); }

double Session::completion() const {
  return truth_.region().empty() ? 0.0 : static_cast<double>(known_cells()) / truth_.region().size();
}

int Session::append_coverage(int64_t tick, RunResult* r) const {
  RunSummary& s = r->summary;
  const int known = known_count_.region_cells();
  const double t = tick * dt_;
  const double completion = truth_.region().empty() ? 0.0 : static_cast<double>(known) / truth_.region().size();
  r->coverage.push_back({t, distance_m_, known * cell_area_, completion});
  if (s.t90_s < 0 && completion >= 0.90) s.t90_s = t;
  if (s.t95_s < 0 && completion >= 0.95) s.t95_s = t;
  if (s.t99_s < 0 && completion >= 0.99) {
    s.t99_s = t;
    s.d99_m = distance_m_;
  }
  return known;
}

double Session::record_coverage(int64_t tick) {
  known_ = append_coverage(tick, &result_);
  if (known_ > best_known_) {
    best_known_ = known_;
    best_known_tick_ = tick;
  }
  return result_.coverage.back().completion;
}

void Session::sense() {
  if (sensed_ || finished()) return;
  sensed_ = true;
  if (tick_ % scan_ticks_ != 0) return;
  const double t = tick_ * dt_;
  const Pose2 truth = physics_.pose();
  // The beams leave from where the robot is; the faults change what it
  // hears; the scan goes into the map where the robot believes it is.
  lidar_.scan(physics_, truth, &scan_);
  faults_.apply(&scan_);
  bool refused = false;
  if (localised_) {
    Pose2 belief = odometry_.estimate();
    if (config_.scan_matching.enabled && mapper_.grid().width() > 0) {
      ScanMatcherOptions mo = config_.scan_matching.matcher;
      mo.max_range_m = config_.mapper.mapping_range_m;
      mo.position_sigma_m = odometry_.position_sigma_m();
      mo.heading_sigma_rad = odometry_.heading_sigma_rad();
      const ScanMatch m = match_scan(mapper_.grid(), scan_, belief, mo, refine_map_ ? &refine_map_->grid() : nullptr);
      if (m.ok) {
        belief = m.pose;
        odometry_.correct(belief);
        ++scan_matches_;
        refused_in_row_ = 0;
      } else if (m.returns >= mo.min_returns && refused_in_row_ < config_.scan_matching.max_refused_scans) {
        // A scan that fits the map nowhere in the window is left out of
        // it, as a SLAM front end drops it: inserted at the prediction, a
        // turn the odometry got wrong would draw a rotated copy of every
        // wall into the map for good. The robot goes on on its odometry;
        // the next scan is searched over the wider window its grown drift
        // asks for. After max_refused_scans in a row the prediction is
        // mapped after all (a robot that has lost its map still maps).
        ++scans_refused_;
        ++refused_in_row_;
        refused = true;
      } else {
        refused_in_row_ = 0;
      }
    }
    scan_.pose = belief;
    const double e = distance(truth.position(), belief.position());
    if (trace_) {
      std::fprintf(stderr, "t=%.1f pose error %.3f m %.2f deg\n", t, e,
                   rad_to_deg(wrap_angle(belief.yaw - truth.yaw)));
    }
    pose_err_sq_sum_ += e * e;
    ++pose_err_count_;
  } else {
    ++pose_err_count_;  // error 0
  }
  pose_ = scan_.pose;
  if (refused) {
    // Neither mapped nor planned on; navigation's events wait for the next
    // planner cycle.
    result_.trajectory.push_back({t, truth.x, truth.y, truth.yaw});
    return;
  }
  mapper_.insert(scan_);
  if (refine_map_) refine_map_->insert(scan_);
  known_count_.apply(mapper_.last_changes());
  nav_.map_updated(mapper_.grid(), mapper_.last_changes());
  // The trajectory is the true one (ground truth, as the metrics).
  result_.trajectory.push_back({t, truth.x, truth.y, truth.yaw});
  last_events_.swap(events_);
  events_.clear();
  if (planner_) plan_cycle(t);
}

void Session::plan_cycle(double t) {
  PlannerInput in;
  in.map = &mapper_.grid();
  in.costmap = &nav_.costmap();
  in.pose = pose_;
  in.scan = &scan_;
  in.time_s = t;
  in.navigating = nav_.active();
  in.events = last_events_;
  in.dirty_lo = mapper_.last_lo();
  in.dirty_hi = mapper_.last_hi();
  in.changes = &mapper_.last_changes();
  auto p0 = std::chrono::steady_clock::now();
  PlannerDecision decision = planner_->plan(in);
  planner_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - p0).count());
  ++result_.summary.planner_cycles;
  const bool done = decision.kind == PlannerDecision::Kind::kDone;
  if (trace_) {
    for (const NavEvent& e : in.events) {
      std::fprintf(stderr, "t=%.1f nav %s (%.2f, %.2f)\n", t,
                   e.kind == NavEvent::Kind::kReached ? "reached" : "unreachable", e.goal.x, e.goal.y);
    }
    if (decision.kind == PlannerDecision::Kind::kGoal) {
      std::fprintf(stderr, "t=%.1f goal (%.2f, %.2f) from (%.2f, %.2f)\n", t, decision.goal.x, decision.goal.y,
                   pose_.x, pose_.y);
    }
  }
  if (decision.kind == PlannerDecision::Kind::kFail) {
    // The planner could not go on (a Python planner raised); it has said
    // why. The run ends here, and its caller writes nothing.
    status_ = RunStatus::kFailed;
    return;
  }
  if (decision.kind == PlannerDecision::Kind::kGoal) nav_.set_goal(decision.goal, decision.look, decision.goal_id, decision.tolerance_m);
  if (hooks_.on_cycle) {
    PlannerDebug dbg = planner_->debug();
    CycleView view;
    view.t = t;
    view.map = &mapper_.grid();
    view.pose = pose_;
    view.scan = &scan_;
    view.debug = &dbg;
    view.trajectory = &result_.trajectory;
    view.completion = result_.coverage.empty() ? 0.0 : result_.coverage.back().completion;
    view.distance_m = distance_m_;
    view.decision = done ? CycleDecision::kDone
                         : (decision.kind == PlannerDecision::Kind::kGoal ? CycleDecision::kGo : CycleDecision::kKeep);
    hooks_.on_cycle(view);
  }
  if (done) status_ = RunStatus::kComplete;
}

void Session::act(const std::optional<DriveCommand>& command) {
  sense();
  if (finished()) return;
  const double t = tick_ * dt_;
  if (tick_ % coverage_ticks_ == 0) {
    double completion = record_coverage(tick_);
    if (hooks_.progress && tick_ % config_.sim.step_hz == 0) hooks_.progress({t, completion, distance_m_});
  }
  if (tick_ >= max_ticks_) {
    status_ = RunStatus::kTimeout;
    return;
  }
  if (tick_ - best_known_tick_ >= stuck_ticks_) {
    status_ = RunStatus::kStuck;
    return;
  }
  if (hooks_.should_stop && tick_ % config_.sim.step_hz == 0 && hooks_.should_stop()) {
    status_ = RunStatus::kInterrupted;
    return;
  }
  RunSummary& s = result_.summary;
  Pose2 before = physics_.pose();
  // Navigation runs every tick (its controller and reports keep time) even
  // when the caller's command replaces what it says.
  DriveCommand cmd = nav_.update(localised_ ? odometry_.estimate() : before, t, &events_);
  if (command) cmd = *command;
  physics_.step(cmd.v_mps, cmd.w_radps);
  for (const Vec2& contact : physics_.episodes_begun()) {
    const bool mapped = contact_mapped(mapper_.grid(), contact);
    (mapped ? s.collisions_mapped : s.collisions_unmapped)++;
    if (trace_) {
      std::fprintf(stderr, "t=%.2f contact %s at (%.2f, %.2f), robot (%.2f, %.2f) v %.2f\n", t,
                   mapped ? "mapped" : "unmapped", contact.x, contact.y, physics_.pose().x, physics_.pose().y,
                   physics_.speed_mps());
    }
  }
  Pose2 after = physics_.pose();
  if (localised_) odometry_.step(before, after);
  if (config_.robot.bumper) feel_contacts(after);
  if (config_.robot.stall_window_s > 0.0) feel_stall(cmd.v_mps, localised_ ? odometry_.estimate() : after);
  distance_m_ += distance(before.position(), after.position());
  ++tick_;
  sensed_ = false;
}

// The bumper: each contact begun this step within +-90 deg of the heading
// is where the robot believes it is, relative to its body: the point half a
// cell past the contact, along the bearing, is marked an obstacle at the
// bottom of the body, below any LiDAR plane.
void Session::mark_felt(Vec2 p) {
  const auto z_lo = static_cast<float>(config_.robot.ground_clearance_m);
  const auto z_hi = static_cast<float>(config_.robot.ground_clearance_m + 0.05);
  mapper_.mark_obstacle(p, z_lo, z_hi);
}

void Session::feel_contacts(const Pose2& truth) {
  const Pose2 belief = localised_ ? odometry_.estimate() : truth;
  const double reach = 0.5 * config_.mapper.resolution_m;
  for (const Vec2& contact : physics_.episodes_begun()) {
    const Vec2 rel{contact.x - truth.x, contact.y - truth.y};
    const double r = norm(rel);
    if (r < 1e-9) continue;
    const double bearing = wrap_angle(std::atan2(rel.y, rel.x) - truth.yaw);
    if (std::fabs(bearing) > 0.5 * kPi) continue;
    const double a = belief.yaw + bearing, d = r + reach;
    mark_felt({belief.x + d * std::cos(a), belief.y + d * std::sin(a)});
    if (trace_) std::fprintf(stderr, "bumper: contact at %.0f deg marked\n", rad_to_deg(bearing));
  }
}

// Stall detection: a window of steps that all asked the robot forward, over
// which the estimate moved less than a fifth of what was asked, ends in
// marks half a cell past the body's front, on the arc +-60 deg about the
// heading.
// A step that does not ask forward (a turn on the spot, a back-off) closes
// the window without a verdict.
void Session::feel_stall(double v, const Pose2& belief) {
  const double t = (tick_ + 1) * dt_;
  if (v <= 1e-3) {
    stall_start_s_ = -1.0;
    return;
  }
  if (stall_start_s_ < 0.0) {
    stall_start_s_ = t;
    stall_asked_m_ = 0.0;
    stall_from_ = belief.position();
  }
  stall_asked_m_ += v * dt_;
  if (t - stall_start_s_ < config_.robot.stall_window_s) return;
  const double moved = distance(belief.position(), stall_from_);
  stall_start_s_ = -1.0;
  if (moved >= 0.2 * stall_asked_m_) return;
  // A stall says the front pushes against something, not where across the
  // front: the arc of kStallArcHalfRad either side of the heading is marked,
  // at most half a cell between marks, and navigation leaves it backwards
  // rather than along the obstacle. One point on the heading, as before:
  // the robot touched the same box beside its mark seconds later, the
  // contact then counted mapped (TurtleBot3 Burger, generated hazards
  // worlds 24 and 93 with HPHS, 135 with TARE: 1 mapped contact each; 0
  // with an arc of +-30 or +-60 deg, stalls 1, 4, 5 -> 1, 1, 1 or 2). At
  // +-30 deg the Burger's frontier run on indoor 2 (seed 3) slid along a
  // pendulum's 0.8 m base disc, 2 cm high, and touched it 5 cm beside the
  // arc (counted mapped); at +-60 deg it backs away.
  const double d = config_.robot.radius_m + 0.5 * config_.mapper.resolution_m;
  const int n = static_cast<int>(std::ceil(2.0 * kStallArcHalfRad * d / (0.5 * config_.mapper.resolution_m)));
  for (int k = 0; k <= n; ++k) {
    const double a = belief.yaw - kStallArcHalfRad + 2.0 * kStallArcHalfRad * k / n;
    mark_felt({belief.x + d * std::cos(a), belief.y + d * std::sin(a)});
  }
  ++stalls_;
  if (trace_) {
    std::fprintf(stderr, "t=%.2f stall: asked %.2f m, moved %.2f m; marked the front arc\n", t, stall_asked_m_, moved);
  }
}

void Session::run_scan_cycle(const std::optional<DriveCommand>& command) {
  act(command);
  while (!finished() && tick_ % scan_ticks_ != 0) act(command);
  sense();
}

void Session::stop(RunStatus status) {
  if (!finished()) status_ = status;
}

RunResult Session::finish() {
  stop(RunStatus::kInterrupted);
  return result();
}

RunResult Session::result() const {
  // Final figures at this moment, on a copy: the session goes on.
  RunResult r = result_;
  RunSummary& s = r.summary;
  s.status = status_;
  s.sim_time_s = tick_ * dt_;
  const int known = append_coverage(tick_, &r);
  s.distance_m = distance_m_;
  s.completion = r.coverage.back().completion;
  s.completion_free = truth_.free_region().empty()
                          ? 0.0
                          : static_cast<double>(known_count_.free_region_cells()) / truth_.free_region().size();
  s.explored_area_m2 = known * cell_area_;
  s.exploration_rate_m2_per_m = distance_m_ > 0 ? s.explored_area_m2 / distance_m_ : 0.0;
  s.collisions = physics_.collisions();
  // What the map got wrong, against the true pose and the ground truth.
  const Pose2 truth = physics_.pose(), belief = estimate();
  s.final_pose_error_m = distance(truth.position(), belief.position());
  s.final_heading_error_deg = std::fabs(wrap_angle(truth.yaw - belief.yaw)) * 180.0 / kPi;
  s.rms_position_error_m = pose_err_count_ > 0 ? std::sqrt(pose_err_sq_sum_ / pose_err_count_) : 0.0;
  const MapAccuracy acc = truth_.map_accuracy(mapper_.grid(), 0.2);
  s.map_occupied_accuracy = acc.occupied;
  s.map_free_accuracy = acc.free;
  s.scan_matches = scan_matches_;
  s.scans_refused = scans_refused_;
  s.stalls = stalls_;
  r.map = mapper_.grid();
  for (const CellIndex& c : truth_.free_region()) {
    if (!truth_.occupied(c) && !truth_.in_region(c)) r.never_observable.push_back(c);
  }
  if (planner_) r.last_debug = planner_->debug();

  RunTiming& tm = r.timing;
  tm.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  tm.real_time_factor = tm.wall_s > 0 ? s.sim_time_s / tm.wall_s : 0.0;
  if (!planner_ms_.empty()) {
    double sum = 0;
    for (double v : planner_ms_) sum += v;
    tm.planner_ms_mean = sum / planner_ms_.size();
    std::vector<double> sorted = planner_ms_;
    size_t k = std::min(sorted.size() - 1, static_cast<size_t>(std::ceil(0.99 * sorted.size())) - 1);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
    tm.planner_ms_p99 = sorted[k];
  }
  tm.peak_rss_mb = peak_rss_mb();
  return r;
}

}  // namespace hphs
