#include "planner/navigation/navigation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>

namespace hphs {

Navigation::Navigation(const NavigationOptions& options)
    : options_(options), costmap_(options.costmap) {}

void Navigation::set_goal(Vec2 goal, bool look, uint64_t goal_id, double tolerance_m) {
  // Being wedged is the robot's state, not the goal's. A goal that replaces
  // another while driving keeps the stuck window, the recovery count (until
  // the robot has moved away from where the last recovery began) and a
  // recovery under way; otherwise a planner that switches goals every few
  // seconds would keep a robot pressed against an obstacle it cannot see.
  const bool switching = active_;
  if (!switching || distance(last_pos_, recovery_pos_) > options_.stuck_distance_m) recoveries_ = 0;
  if (!switching) {
    mode_ = Mode::kFollow;
    history_.clear();
  }
  goal_ = goal;
  goal_id_ = goal_id;
  tolerance_m_ = tolerance_m > 0.0 ? tolerance_m : options_.goal_tolerance_m;
  active_ = true;
  need_plan_ = true;
  look_ = look;
  viewing_ = false;
  progress_started_ = false;
}

void Navigation::clear_goal() {
  active_ = false;
  path_.clear();
  mode_ = Mode::kFollow;
}

void Navigation::map_updated(const OccupancyGrid& map, CellIndex lo, CellIndex hi) {
  map_ = &map;
  costmap_.update(map, lo, hi);
  blocked_check_ = true;
  corridor_changed_ = true;  // no list of changes: assume the corridor is touched
}

void Navigation::map_updated(const OccupancyGrid& map, const std::vector<CellChange>& changes) {
  map_ = &map;
  costmap_.update(map, changes);
  blocked_check_ = true;
  note_changes(changes);
}

void Navigation::note_changes(const std::vector<CellChange>& changes) {
  if (options_.periodic_replan || corridor_changed_ || changes.empty() || path_.empty()) return;
  const OccupancyGrid& map = *map_;
  if (map.generation() != corridor_generation_) {
    corridor_changed_ = true;  // the window moved: the marks no longer index these cells
    return;
  }
  for (const CellChange& c : changes) {
    if (!map.contains(c.cell)) continue;
    const size_t i = static_cast<size_t>(map.index(c.cell));
    if (corridor_plan_[i] == plan_id_ && corridor_index_[i] >= path_index_) {
      corridor_changed_ = true;
      return;
    }
  }
}

void Navigation::mark_corridor(const std::vector<CellIndex>& cells) {
  const OccupancyGrid& map = *map_;
  const size_t n = static_cast<size_t>(map.width()) * map.height();
  if (corridor_plan_.size() != n || corridor_generation_ != map.generation()) {
    corridor_plan_.assign(n, 0);
    corridor_index_.assign(n, 0);
    plan_id_ = 0;
  }
  corridor_generation_ = map.generation();
  ++plan_id_;
  corridor_changed_ = false;
  const int r = static_cast<int>(std::ceil(options_.costmap.soft_radius_m / map.resolution()));
  const int w = map.width(), h = map.height();
  // cells[0] is the start cell; path_ index k is cells[k] for k >= 1 (path_[0]
  // is the pose), so a cell's mark is its path index.
  for (size_t k = 0; k < cells.size(); ++k) {
    const int x = cells[k].x - map.origin_x(), y = cells[k].y - map.origin_y();
    const int x0 = std::max(0, x - r), x1 = std::min(w - 1, x + r);
    for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy) {
      const size_t row = static_cast<size_t>(yy) * w;
      for (int xx = x0; xx <= x1; ++xx) {
        corridor_plan_[row + xx] = plan_id_;
        corridor_index_[row + xx] = static_cast<uint32_t>(k);
      }
    }
  }
}

double Navigation::remaining_m(Vec2 p) const {
  if (path_.empty()) return distance(p, goal_);
  const size_t next = std::min(path_index_ + 1, path_.size() - 1);
  double len = distance(p, path_[next]);
  for (size_t i = next + 1; i < path_.size(); ++i) len += distance(path_[i - 1], path_[i]);
  return len;
}

bool Navigation::progress_ok(double remaining, double t) {
  if (!progress_started_ || remaining < best_remaining_m_ - options_.progress_distance_m) {
    progress_started_ = true;
    best_remaining_m_ = remaining;
    best_since_s_ = t;
    return true;
  }
  return t - best_since_s_ <= options_.progress_timeout_s;
}

bool Navigation::plan(const Pose2& pose) {
  need_plan_ = false;
  ++replans_;
  path_.clear();
  path_index_ = 0;
  off_path_m_ = 0.0;
  if (map_ == nullptr) return false;
  const OccupancyGrid& map = *map_;
  CellIndex start = map.cell_of(pose.position());
  CellIndex goal = map.cell_of(goal_);
  // The robot may stand inside the inflation (after a graze); plan from the
  // nearest cell it may occupy. A goal there moves to the nearest free cell.
  start_boxed_ = false;
  if (!map.contains(start)) return false;
  start_boxed_ = !costmap_.traversable_at(map.index(start));
  if (!GridSearch::start_near(costmap_, pose.position(), &start)) return false;
  std::vector<CellIndex> cells;
  const CellIndex target = goal;
  bool reachable = !viewing_;
  if (reachable && (!map.contains(goal) || !costmap_.traversable_at(map.index(goal)))) {
    reachable = GridSearch::nearest_traversable(costmap_, goal, options_.goal_snap_radius_m, &goal);
  }
  if (reachable) reachable = search_.astar(costmap_, start, goal, &cells);
  if (!reachable && map.contains(goal) && costmap_.traversable_at(map.index(goal)) && !trail_.empty()) {
    // Back the way the robot came (Navigation::trail_), to a goal it may stand at.
    std::vector<uint8_t> trail(static_cast<size_t>(map.width()) * map.height(), 0);
    for (const uint64_t key : trail_) {
      const CellIndex c{static_cast<int32_t>(static_cast<uint32_t>(key >> 32)), static_cast<int32_t>(static_cast<uint32_t>(key))};
      if (map.contains(c)) trail[map.index(c)] = 1;
    }
    reachable = search_.astar(costmap_, start, goal, &cells, &trail);
  }
  if (!reachable) {
    // No path to the goal: a place to look at it from. The last view point
    // is kept while it still sees something new, so the path does not
    // jump between equivalent ones.
    if (!look_ || options_.view_point_range_m <= 0.0 || !map.contains(target)) return false;
    const bool keep = viewing_ && map.contains(view_cell_) && costmap_.traversable_at(map.index(view_cell_)) &&
                      view_reveals(map, view_cell_, target, options_.view_point_range_m);
    if (!keep && !find_view_cell(start, pose.position(), target, &view_cell_)) {
      viewing_ = false;
      return false;
    }
    viewing_ = true;
    if (!search_.astar(costmap_, start, view_cell_, &cells)) {
      viewing_ = false;
      return false;
    }
  }
  path_.reserve(cells.size() + 1);
  path_.push_back(pose.position());
  for (size_t i = 1; i < cells.size(); ++i) path_.push_back(map.center_of(cells[i]));
  if (!options_.periodic_replan) mark_corridor(cells);
  return true;
}

namespace {
// An unknown cell with an occupied 4-neighbour: part of a mapped wall's
// outline that no beam resolved. Measured against "between two occupied
// cells" (one-cell holes only), which let more looks through (30 hazards
// worlds: HPHS 171 against 153 m mean distance, TDLE 23 against 26 runs at
// >= 99 %).
bool beside_occupied(const OccupancyGrid& map, CellIndex c) {
  for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                            CellIndex{c.x, c.y - 1}}) {
    if (map.contains(n) && map.state_at(map.index(n)) == CellState::kOccupied) return true;
  }
  return false;
}
}  // namespace

bool view_reveals(const OccupancyGrid& map, CellIndex from, CellIndex goal, double range_m) {
  const int dx = goal.x - from.x, dy = goal.y - from.y;
  const double len = std::hypot(dx, dy);
  if (len * map.resolution() > range_m) return false;
  // The line continued two cells past the goal: a frontier's unknown side
  // lies just beyond the free cell the planner named.
  CellIndex end = goal;
  if (len > 0.0) end = {goal.x + static_cast<int>(std::lround(2.0 * dx / len)),
                        goal.y + static_cast<int>(std::lround(2.0 * dy / len))};
  // A line visits max(|dx|, |dy|) + 1 cells up to the goal.
  const int to_goal = std::max(std::abs(dx), std::abs(dy)) + 1;
  int visited = 0;
  bool blocked = false, unknown = false;
  walk_line(from, end, [&](CellIndex c) {
    const bool past_goal = ++visited > to_goal;
    if (past_goal && unknown) return false;
    if (!map.contains(c)) {
      blocked = !past_goal;
      return false;
    }
    const CellState s = map.state_at(map.index(c));
    if (s == CellState::kOccupied) {
      // Before the goal a wall blocks the look; past it, it only ends it.
      blocked = !past_goal;
      return false;
    }
    if (s == CellState::kUnknown) {
      // Before the goal, an unknown cell beside an occupied one is a hole
      // in a wall mapped at a grazing angle, not an opening: the line is
      // blocked there (looks "through" such holes drove the robot to view
      // points that saw nothing, back and forth; hazards world 81).
      if (!past_goal && beside_occupied(map, c)) {
        blocked = true;
        return false;
      }
      unknown = true;
    }
    return true;
  });
  return !blocked && unknown;
}

namespace {
// A cell a look may be taken from: known free, and not within
// min_from_robot_m of the robot (its last scan already holds that view).
bool may_look_from(const OccupancyGrid& map, CellIndex c, Vec2 robot, double min_from_robot_m) {
  return distance(map.center_of(c), robot) >= min_from_robot_m && map.state_at(map.index(c)) == CellState::kFree;
}

// From c, goal lies within range_m and view_reveals it.
bool views(const OccupancyGrid& map, CellIndex c, CellIndex goal, double range_m) {
  return std::hypot(c.x - goal.x, c.y - goal.y) <= range_m / map.resolution() && view_reveals(map, c, goal, range_m);
}

// Unknown cells a look from `from` toward `goal` could map: a fan of nine
// rays, +-12 deg about the line through the goal, out to range_m, each
// ended by an occupied cell, the map's edge, or an unknown cell beside an
// occupied one (a wall's unresolved outline, not an opening).
int view_gain(const OccupancyGrid& map, CellIndex from, CellIndex goal, double range_m) {
  constexpr int kRays = 9;
  constexpr double kFanRad = 12.0 * kPi / 180.0;
  const double base = std::atan2(goal.y - from.y, goal.x - from.x);
  const double r = range_m / map.resolution();
  int gain = 0;
  for (int k = 0; k < kRays; ++k) {
    const double a = base + kFanRad * (2.0 * k / (kRays - 1) - 1.0);
    const CellIndex end{from.x + static_cast<int>(std::lround(r * std::cos(a))),
                        from.y + static_cast<int>(std::lround(r * std::sin(a)))};
    walk_line(from, end, [&](CellIndex c) {
      if (!map.contains(c)) return false;
      const CellState s = map.state_at(map.index(c));
      if (s == CellState::kOccupied) return false;
      if (s == CellState::kUnknown) {
        if (beside_occupied(map, c)) return false;
        ++gain;
      }
      return true;
    });
  }
  return gain;
}
}  // namespace

int nearest_view_point(GridSearch* search, const Costmap& costmap, CellIndex start, Vec2 robot,
                       const std::vector<CellIndex>& goals, double range_m, double min_from_robot_m,
                       CellIndex* cell) {
  const OccupancyGrid& map = costmap.map();
  int found = -1;
  search->dijkstra(costmap, start, 1e9, [&](CellIndex c, double) {
    if (!may_look_from(map, c, robot, min_from_robot_m)) return true;
    for (size_t k = 0; k < goals.size(); ++k) {
      if (!views(map, c, goals[k], range_m)) continue;
      *cell = c;
      found = static_cast<int>(k);
      return false;
    }
    return true;
  }, /*known_free_only=*/true);
  return found;
}

bool Navigation::find_view_cell(CellIndex start, Vec2 robot, CellIndex goal, CellIndex* out) {
  if (options_.view_point_slack_m <= 0.0) {
    return nearest_view_point(&search_, costmap_, start, robot, {goal}, options_.view_point_range_m,
                              options_.goal_tolerance_m, out) == 0;
  }
  // Of the view points at most view_point_slack_m farther by path than the
  // nearest, the one whose look could map the most (view_gain). The nearest
  // alone often looked through a slit at a sliver of the room behind it,
  // mapped a few cells, and the planner gave the place up.
  const OccupancyGrid& map = costmap_.map();
  double first = -1.0;
  int best_gain = -1;
  search_.dijkstra(costmap_, start, 1e9, [&](CellIndex c, double d) {
    if (first >= 0.0 && d > first + options_.view_point_slack_m) return false;
    if (!may_look_from(map, c, robot, options_.goal_tolerance_m) ||
        !views(map, c, goal, options_.view_point_range_m)) {
      return true;
    }
    if (first < 0.0) first = d;
    const int g = view_gain(map, c, goal, options_.view_point_range_m);
    if (g > best_gain) {
      best_gain = g;
      *out = c;
    }
    return true;
  }, /*known_free_only=*/true);
  return best_gain >= 0;
}

bool Navigation::path_blocked() const {
  // Only the part ahead matters; the costmap was refreshed with the map.
  const OccupancyGrid& map = *map_;
  for (size_t i = path_index_; i < path_.size(); ++i) {
    CellIndex c = map.cell_of(path_[i]);
    if (!map.contains(c) || map.state_at(map.index(c)) == CellState::kOccupied) return true;
    if (i > path_index_ + 3 && costmap_.lethal_at(map.index(c))) return true;
  }
  return false;
}

bool Navigation::segment_clear(Vec2 a, Vec2 b) const {
  const OccupancyGrid& map = *map_;
  const CellIndex ca = map.cell_of(a);
  bool clear = true;
  walk_line(ca, map.cell_of(b), [&](CellIndex c) {
    // The robot's own neighbourhood may be inside the inflation; judge the rest.
    if (std::abs(c.x - ca.x) <= 2 && std::abs(c.y - ca.y) <= 2) return true;
    clear = map.contains(c) && costmap_.traversable_at(map.index(c));
    return clear;
  });
  return clear;
}

void Navigation::fail(std::vector<NavEvent>* events) {
  events->push_back({NavEvent::Kind::kUnreachable, goal_, goal_id_});
  clear_goal();
}

DriveCommand Navigation::update(const Pose2& pose, double t, std::vector<NavEvent>* events) {
  if (map_ != nullptr) {
    const CellIndex c = map_->cell_of(pose.position());
    trail_.insert(static_cast<uint64_t>(static_cast<uint32_t>(c.x)) << 32 | static_cast<uint32_t>(c.y));
  }
  DriveCommand cmd = command(pose, t, events);
  // The speed the robot will have: the command within the acceleration
  // limit (the arc check's stopping distance starts from it).
  const double dt = last_t_ < 0 ? 0.0 : std::max(0.0, t - last_t_);
  last_t_ = t;
  const double dv = options_.max_accel_mps2 * dt;
  v_est_ = std::clamp(cmd.v_mps, v_est_ - dv, v_est_ + dv);
  const double w_max = deg_to_rad(options_.max_yaw_rate_dps);
  const double dw = deg_to_rad(options_.max_yaw_accel_dps2) * dt;
  w_est_ = std::clamp(std::clamp(cmd.w_radps, -w_max, w_max), w_est_ - dw, w_est_ + dw);
  return cmd;
}

DriveCommand Navigation::command(const Pose2& pose, double t, std::vector<NavEvent>* events) {
  if (!active_) return {};
  const Vec2 p = pose.position();
  last_pos_ = p;
  if (at_goal(p)) {
    events->push_back({NavEvent::Kind::kReached, goal_, goal_id_});
    clear_goal();
    return {};
  }
  // A recovery under way, then the path (re-planned when due, and the
  // progress watchdog), then the stuck check; else follow the path.
  if (std::optional<DriveCommand> c = recovery_step(pose, t)) return *c;
  if (std::optional<DriveCommand> c = keep_path(pose, t, events)) return *c;
  if (std::optional<DriveCommand> c = stuck_check(p, t, events)) return *c;
  return follow(pose);
}

bool Navigation::at_goal(Vec2 p) const {
  const Vec2 end = path_.empty() ? goal_ : path_.back();
  return distance(p, goal_) < tolerance_m_ || (!path_.empty() && distance(p, end) < 0.5 * tolerance_m_);
}

DriveCommand Navigation::begin_recovery(Vec2 p, double t) {
  recovery_pos_ = p;
  mode_ = Mode::kBackOff;
  mode_until_s_ = t + options_.recovery_backoff_s;
  turn_sign_ = (recoveries_ % 2 == 1) ? 1.0 : -1.0;
  history_.clear();
  return {-options_.recovery_speed_mps, 0.0};
}

std::optional<DriveCommand> Navigation::recovery_step(const Pose2& pose, double t) {
  const Vec2 p = pose.position();
  if (mode_ == Mode::kBackOff) {
    // Backing off blindly could press the back into a mapped wall.
    if (t < mode_until_s_ &&
        arc_safe(pose, -options_.recovery_speed_mps, 0.0, clearance(p, 1.0), options_.safety_margin_m)) {
      return DriveCommand{-options_.recovery_speed_mps, 0.0};
    }
    mode_ = Mode::kTurn;
    mode_until_s_ = t + options_.recovery_turn_s;
  }
  if (mode_ == Mode::kTurn) {
    if (t < mode_until_s_) return DriveCommand{0.0, turn_sign_ * deg_to_rad(options_.max_yaw_rate_dps)};
    mode_ = Mode::kFollow;
    need_plan_ = true;
    history_.clear();
  }
  return std::nullopt;
}

std::optional<DriveCommand> Navigation::keep_path(const Pose2& pose, double t, std::vector<NavEvent>* events) {
  const Vec2 p = pose.position();
  const bool period = t - last_plan_s_ >= options_.replan_period_s;
  bool replan = need_plan_ || (period && options_.periodic_replan);
  if (!replan && blocked_check_) replan = path_blocked();
  blocked_check_ = false;
  // Strayed by more than half the look-ahead (a recovery, a wide swing):
  // the path behind no longer leads from here.
  // A view point's path is searched again every period: the goal itself
  // may have become reachable anywhere on the map.
  if (!replan && period) replan = corridor_changed_ || viewing_ || off_path_m_ > 0.5 * options_.lookahead_m;
  if (!replan && period) {
    // The path holds: only the watchdog's check, along the path ahead.
    last_plan_s_ = t;
    if (!progress_ok(remaining_m(p), t)) {
      fail(events);
      return DriveCommand{};
    }
  }
  if (replan) {
    last_plan_s_ = t;
    bool planned = plan(pose);
    if (planned) {
      double remaining = 0.0;
      for (size_t i = 1; i < path_.size(); ++i) remaining += distance(path_[i - 1], path_[i]);
      if (!progress_ok(remaining, t)) {
        fail(events);
        return DriveCommand{};
      }
    }
    if (!planned) {
      // Wedged into a spot the search cannot leave: try a recovery first.
      if (start_boxed_ && recoveries_ < options_.max_recoveries) {
        ++recoveries_;
        return begin_recovery(p, t);
      }
      fail(events);
      return DriveCommand{};
    }
  }
  return std::nullopt;
}

std::optional<DriveCommand> Navigation::stuck_check(Vec2 p, double t, std::vector<NavEvent>* events) {
  // Stuck: commanded to move but the position did not change enough.
  history_.push_back({t, p});
  while (history_.size() > 1 && t - history_[1].first >= options_.stuck_window_s) history_.pop_front();
  if (t - history_.front().first >= options_.stuck_window_s) {
    double moved = 0.0;
    for (const auto& h : history_) moved = std::max(moved, distance(h.second, history_.front().second));
    if (moved < options_.stuck_distance_m) {
      if (++recoveries_ > options_.max_recoveries) {
        fail(events);
        return DriveCommand{};
      }
      return begin_recovery(p, t);
    }
  }
  return std::nullopt;
}

double Navigation::clearance(Vec2 p, double cap) const {
  const OccupancyGrid& map = *map_;
  const double res = map.resolution();
  const CellIndex c = map.cell_of(p);
  // The costmap's centre-to-centre distance bounds the answer from below
  // (p lies anywhere in its cell, the obstacle anywhere in its own): most
  // points are decided without looking at the map.
  if (map.contains(c)) {
    const double centre = std::sqrt(static_cast<double>(costmap_.dist2_at(map.index(c)))) * res;
    if (centre - std::sqrt(2.0) * res >= cap) return cap;
  }
  const int r = static_cast<int>(std::ceil(cap / res)) + 1;
  double best2 = cap * cap;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex q{c.x + dx, c.y + dy};
      if (map.state(q) != CellState::kOccupied) continue;
      const double x0 = q.x * res, y0 = q.y * res;
      const double ex = std::max({x0 - p.x, 0.0, p.x - (x0 + res)});
      const double ey = std::max({y0 - p.y, 0.0, p.y - (y0 + res)});
      best2 = std::min(best2, ex * ex + ey * ey);
    }
  }
  return std::sqrt(best2);
}

bool drive_arc(const Pose2& pose, double v0, double w0, DriveCommand cmd, const NavigationOptions& o,
               double step_m, const std::function<bool(const Pose2&)>& visit) {
  // The drive's law (sim/truth/physics.cc applies the same): the speed and
  // the yaw rate approach the command at the acceleration limits. The
  // command is held for arc_check_s, then the robot stops at full
  // deceleration along the commanded curvature, as follow() brakes.
  const double a = std::max(0.1, o.max_accel_mps2);
  const double aw = std::max(1e-3, deg_to_rad(o.max_yaw_accel_dps2));
  const double w_max = deg_to_rad(o.max_yaw_rate_dps);
  const double kappa = std::fabs(cmd.v_mps) > 1e-6 ? cmd.w_radps / cmd.v_mps : 0.0;
  double v = v0, w = w0, t = 0.0;
  Pose2 q = pose;
  for (int i = 0; i < 100000; ++i) {
    const bool braking = t >= o.arc_check_s;
    if (braking && std::fabs(v) < 1e-3) break;
    const double vc = braking ? 0.0 : cmd.v_mps;
    const double dt = std::clamp(step_m / std::max({std::fabs(v), std::fabs(vc), 0.05}), 1e-3, 0.05);
    v = std::clamp(vc, v - a * dt, v + a * dt);
    const double wc = std::clamp(braking ? kappa * v : cmd.w_radps, -w_max, w_max);
    w = std::clamp(wc, w - aw * dt, w + aw * dt);
    q.x += v * std::cos(q.yaw) * dt;
    q.y += v * std::sin(q.yaw) * dt;
    q.yaw += w * dt;
    t += dt;
    if (!visit(q)) return false;
  }
  // A last stretch beyond the stop: the command is held until the next
  // control step, and the speed estimate lags a wall that pushes back.
  const double sign = cmd.v_mps < 0 ? -1.0 : 1.0;
  for (double s = step_m; s <= 0.1 + 1e-9; s += step_m) {
    if (!visit({q.x + sign * s * std::cos(q.yaw), q.y + sign * s * std::sin(q.yaw), q.yaw})) return false;
  }
  return true;
}

bool Navigation::arc_safe(const Pose2& pose, double v, double w, double start_clearance, double margin_m) const {
  const double body = options_.costmap.body_radius_m;
  const double need = body + margin_m;
  // A robot already inside the margin may lose a few millimetres per
  // command while it keeps the tight margin; below that it may only hold
  // its clearance or gain some. (An allowance per command alone ratchets:
  // command after command took 5 mm more, into a wall whose face lay
  // inside a cell mapped free.)
  const double keep = std::min(start_clearance, body + options_.tight_margin_m);
  const double floor_m = std::min(need, std::max(start_clearance - 0.005, keep));
  // The arc the robot will really drive from the speed and yaw rate it
  // has, not the circle it is commanded: a fast robot's yaw rate lags a
  // sharp command, and it swings wide (a Jackal braking from 2 m/s drives
  // 0.8 m while its yaw rate builds up for 0.6 s; the circle of a slow,
  // tight command stays within 0.25 m of it).
  return drive_arc(pose, v_est_, w_est_, {v, w}, options_, 0.5 * map_->resolution(),
                   [&](const Pose2& q) { return clearance(q.position(), need) >= floor_m; });
}

// Regulated pure pursuit towards `target`: the command, or a turn on the
// spot (*rotate) when the heading error is too large to drive an arc.
DriveCommand Navigation::track(const Pose2& pose, Vec2 target, double clearance_m, bool* rotate) const {
  const double w_max = deg_to_rad(options_.max_yaw_rate_dps);
  const Vec2 p = pose.position();
  Vec2 d = target - p;
  double dist = std::max(norm(d), 1e-6);
  double alpha = wrap_angle(std::atan2(d.y, d.x) - pose.yaw);
  *rotate = std::fabs(alpha) > deg_to_rad(options_.rotate_in_place_deg);
  if (*rotate) return {0.0, alpha > 0 ? w_max : -w_max};
  double kappa = 2.0 * std::sin(alpha) / dist;
  double v = options_.max_speed_mps * std::max(0.2, std::cos(alpha));
  // Curvature regulation: slow on tight arcs, where the robot's yaw
  // acceleration lags the command and the body swings wide.
  const double radius = std::fabs(kappa) > 1e-9 ? 1.0 / std::fabs(kappa) : 1e9;
  if (radius < options_.regulated_radius_m) v *= radius / options_.regulated_radius_m;
  // Proximity regulation: slow near whatever the map shows.
  const double body = options_.costmap.body_radius_m;
  if (clearance_m < options_.slow_clearance_m) {
    const double f = std::clamp((clearance_m - body) / std::max(1e-6, options_.slow_clearance_m - body), 0.0, 1.0);
    v = std::min(v, options_.min_speed_mps + f * (options_.max_speed_mps - options_.min_speed_mps));
  }
  // Stop at the end of the path without overshooting.
  double remaining = distance(p, path_.empty() ? goal_ : path_.back());
  v = std::min(v, std::sqrt(2.0 * 0.8 * options_.max_accel_mps2 * remaining) + 0.1);
  v = std::max(v, std::min(options_.min_speed_mps, options_.max_speed_mps));
  double w = v * kappa;
  if (std::fabs(w) > w_max) {
    v = w_max / std::fabs(kappa);
    w = w > 0 ? w_max : -w_max;
  }
  return {v, w};
}

DriveCommand Navigation::follow(const Pose2& pose) {
  const Vec2 p = pose.position();
  // Pure pursuit towards a look-ahead point on the path.
  size_t best = path_index_;
  double best_d = 1e18;
  for (size_t i = path_index_; i < std::min(path_.size(), path_index_ + 40); ++i) {
    double d = distance(p, path_[i]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  path_index_ = best;
  off_path_m_ = path_.empty() ? 0.0 : best_d;
  // The look-ahead point: the farthest path point within lookahead_m that
  // the robot sees along a segment clear of the inflation, so pure pursuit
  // does not cut a corner into a wall.
  size_t j = path_index_;
  while (j + 1 < path_.size() && distance(p, path_[j + 1]) < options_.lookahead_m && segment_clear(p, path_[j + 1])) {
    ++j;
  }
  const double c0 = clearance(p, std::max(options_.slow_clearance_m, options_.costmap.body_radius_m +
                                                                         options_.safety_margin_m));
  // Candidates from the look-ahead point back towards the robot, each at
  // full and at reduced speed: the first whose arc keeps clear is driven.
  // A nearer point follows the planned path (which keeps off the walls)
  // more tightly than the chord that cuts the corner.
  DriveCommand cmd;
  bool found = false;
  std::vector<size_t> candidates;
  if (!path_.empty()) {
    const size_t nearest = std::min(path_index_ + 1, path_.size() - 1);
    for (size_t k = std::max(j, nearest); k > nearest; k = k >= 2 ? k - 2 : 0) candidates.push_back(k);
    candidates.push_back(nearest);
  }
  for (size_t n = 0; n < std::max<size_t>(1, candidates.size()) && !found; ++n) {
    const Vec2 target = path_.empty() ? goal_ : path_[candidates[n]];
    bool rotate = false;
    DriveCommand c = track(pose, target, c0, &rotate);
    if (rotate) {
      // A turn on the spot touches nothing, but a robot still rolling
      // brakes first, along the arc it was on (the one last checked).
      cmd = v_est_ > 0.1 ? DriveCommand{0.0, last_kappa_ * v_est_} : c;
      found = true;
      break;
    }
    for (double scale : {1.0, 0.35}) {
      DriveCommand sc{c.v_mps * scale, c.w_radps * scale};
      if (arc_safe(pose, sc.v_mps, sc.w_radps, c0, options_.safety_margin_m)) {
        cmd = sc;
        found = true;
        break;
      }
    }
  }
  // A passage the costmap lets through may be narrower than the body plus
  // the full margin on both sides (a 0.8 m corridor maps 0.7 m wide when
  // its faces fall just inside their cells). It is driven slowly, keeping
  // the smaller tight margin from every occupied cell's square: the true
  // surface lies inside that square, so the body still touches nothing.
  for (size_t n = 0; n < candidates.size() && !found && options_.tight_margin_m < options_.safety_margin_m; ++n) {
    bool rotate = false;
    DriveCommand c = track(pose, path_[candidates[n]], c0, &rotate);
    if (rotate) break;
    const double v = std::min(c.v_mps, options_.min_speed_mps);
    const DriveCommand sc{v, c.w_radps * v / std::max(1e-6, c.v_mps)};
    if (v_est_ <= v + 0.05 && arc_safe(pose, sc.v_mps, sc.w_radps, c0, options_.tight_margin_m)) {
      cmd = sc;
      found = true;
    }
  }
  if (found && std::fabs(cmd.v_mps) > 1e-6) last_kappa_ = cmd.w_radps / cmd.v_mps;
  if (!found && v_est_ > 0.1) return {0.0, last_kappa_ * v_est_};  // brake along the last arc first
  if (!found) {
    // No arc keeps clear: turn on the spot towards the look-ahead point (the
    // path's direction) or, once facing it, towards the next path point,
    // and let the stuck watchdog act if that does not free it. Either
    // alone leaves a robot facing a heading from which no arc is clear,
    // standing still: towards the next point, a Jackal off the axis of a
    // generated hazards corridor 0.88 m wide faced the wall it was near
    // (the oracle ended stuck at 40 %, world 129); towards the look-ahead
    // point, a Jackal on indoor 2 seed 3 stood facing it for 160 s, and HPHS
    // gave up at 34 %.
    const size_t next = path_.empty() ? 0 : std::min(path_index_ + 1, path_.size() - 1);
    auto heading_error = [&](Vec2 target) {
      const Vec2 d = target - p;
      return wrap_angle(std::atan2(d.y, d.x) - pose.yaw);
    };
    double alpha = heading_error(path_.empty() ? goal_ : path_[std::max(j, next)]);
    if (!path_.empty() && std::fabs(alpha) <= 0.05) alpha = heading_error(path_[next]);
    const double w_max = deg_to_rad(options_.max_yaw_rate_dps);
    cmd = {0.0, std::fabs(alpha) > 0.05 ? std::clamp(3.0 * alpha, -w_max, w_max) : 0.0};
  }
  return cmd;
}

}  // namespace hphs
