#include "planner/navigation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace hphs {

Navigation::Navigation(const NavigationOptions& options)
    : options_(options), costmap_(options.costmap) {}

void Navigation::set_goal(Vec2 goal) {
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
  active_ = true;
  need_plan_ = true;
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
}

void Navigation::map_updated(const OccupancyGrid& map, const std::vector<CellChange>& changes) {
  map_ = &map;
  costmap_.update(map, changes);
  blocked_check_ = true;
}

bool Navigation::plan(const Pose2& pose) {
  need_plan_ = false;
  ++replans_;
  path_.clear();
  path_index_ = 0;
  if (map_ == nullptr) return false;
  const OccupancyGrid& map = *map_;
  CellIndex start = map.cell_of(pose.position());
  CellIndex goal = map.cell_of(goal_);
  // The robot may stand inside the inflation (after a graze); plan from the
  // nearest cell it may occupy. A goal there moves to the nearest free cell.
  start_boxed_ = false;
  if (!map.contains(start)) return false;
  start_boxed_ = !costmap_.traversable_at(map.index(start));
  if (!costmap_.clear_at(map.index(start)) && !GridSearch::nearest_traversable(costmap_, start, 1.0, &start)) {
    return false;
  }
  if (!map.contains(goal) || !costmap_.traversable_at(map.index(goal))) {
    if (!GridSearch::nearest_traversable(costmap_, goal, options_.goal_snap_radius_m, &goal)) {
      return false;
    }
  }
  std::vector<CellIndex> cells;
  if (!search_.astar(costmap_, start, goal, &cells)) return false;
  path_.reserve(cells.size() + 1);
  path_.push_back(pose.position());
  for (size_t i = 1; i < cells.size(); ++i) path_.push_back(map.center_of(cells[i]));
  return true;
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
  events->push_back({NavEvent::Kind::kUnreachable, goal_});
  clear_goal();
}

DriveCommand Navigation::update(const Pose2& pose, double t, std::vector<NavEvent>* events) {
  if (!active_) return {};
  const Vec2 p = pose.position();
  last_pos_ = p;
  const Vec2 end = path_.empty() ? goal_ : path_.back();
  if (distance(p, goal_) < options_.goal_tolerance_m ||
      (!path_.empty() && distance(p, end) < 0.5 * options_.goal_tolerance_m)) {
    events->push_back({NavEvent::Kind::kReached, goal_});
    clear_goal();
    return {};
  }
  const double w_max = deg_to_rad(options_.max_yaw_rate_dps);

  if (mode_ == Mode::kBackOff) {
    if (t < mode_until_s_) return {-0.3, 0.0};
    mode_ = Mode::kTurn;
    mode_until_s_ = t + options_.recovery_turn_s;
  }
  if (mode_ == Mode::kTurn) {
    if (t < mode_until_s_) return {0.0, turn_sign_ * w_max};
    mode_ = Mode::kFollow;
    need_plan_ = true;
    history_.clear();
  }

  bool replan = need_plan_ || t - last_plan_s_ >= options_.replan_period_s;
  if (!replan && blocked_check_) replan = path_blocked();
  blocked_check_ = false;
  if (replan) {
    last_plan_s_ = t;
    bool planned = plan(pose);
    if (planned) {
      double remaining = 0.0;
      for (size_t i = 1; i < path_.size(); ++i) remaining += distance(path_[i - 1], path_[i]);
      if (!progress_started_ || remaining < best_remaining_m_ - options_.progress_distance_m) {
        progress_started_ = true;
        best_remaining_m_ = remaining;
        best_since_s_ = t;
      } else if (t - best_since_s_ > options_.progress_timeout_s) {
        fail(events);
        return {};
      }
    }
    if (!planned) {
      // Wedged into a spot the search cannot leave: try a recovery first.
      if (start_boxed_ && recoveries_ < options_.max_recoveries) {
        ++recoveries_;
        recovery_pos_ = p;
        mode_ = Mode::kBackOff;
        mode_until_s_ = t + options_.recovery_backoff_s;
        turn_sign_ = (recoveries_ % 2 == 1) ? 1.0 : -1.0;
        history_.clear();
        return {-0.3, 0.0};
      }
      fail(events);
      return {};
    }
  }

  // Stuck: commanded to move but the position did not change enough.
  history_.push_back({t, p});
  while (history_.size() > 1 && t - history_[1].first >= options_.stuck_window_s) history_.pop_front();
  if (t - history_.front().first >= options_.stuck_window_s) {
    double moved = 0.0;
    for (const auto& h : history_) moved = std::max(moved, distance(h.second, history_.front().second));
    if (moved < options_.stuck_distance_m) {
      if (++recoveries_ > options_.max_recoveries) {
        fail(events);
        return {};
      }
      recovery_pos_ = p;
      mode_ = Mode::kBackOff;
      mode_until_s_ = t + options_.recovery_backoff_s;
      turn_sign_ = (recoveries_ % 2 == 1) ? 1.0 : -1.0;
      history_.clear();
      return {-0.3, 0.0};
    }
  }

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
  // The look-ahead point: the farthest path point within lookahead_m that
  // the robot sees along a segment clear of the inflation, so pure pursuit
  // does not cut a corner into a wall.
  size_t j = path_index_;
  while (j + 1 < path_.size() && distance(p, path_[j + 1]) < options_.lookahead_m && segment_clear(p, path_[j + 1])) {
    ++j;
  }
  Vec2 target = path_.empty() ? goal_ : path_[j];
  Vec2 d = target - p;
  double dist = std::max(norm(d), 1e-6);
  double alpha = wrap_angle(std::atan2(d.y, d.x) - pose.yaw);
  if (std::fabs(alpha) > deg_to_rad(options_.rotate_in_place_deg)) {
    return {0.0, alpha > 0 ? w_max : -w_max};
  }
  double kappa = 2.0 * std::sin(alpha) / dist;
  double v = options_.max_speed_mps * std::max(0.2, std::cos(alpha));
  // Stop at the end of the path without overshooting.
  double remaining = distance(p, path_.empty() ? goal_ : path_.back());
  v = std::min(v, std::sqrt(2.0 * 0.8 * options_.max_accel_mps2 * remaining) + 0.1);
  double w = v * kappa;
  if (std::fabs(w) > w_max) {
    v = w_max / std::fabs(kappa);
    w = w > 0 ? w_max : -w_max;
  }
  return {v, w};
}

}  // namespace hphs
