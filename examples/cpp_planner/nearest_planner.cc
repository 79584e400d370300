#include "nearest_planner.h"

#include <cmath>

namespace nearest {

using hphs::CellIndex;
using hphs::NavEvent;
using hphs::OccupancyGrid;
using hphs::PlannerDecision;
using hphs::Vec2;

NearestPlanner::NearestPlanner(const NearestOptions& options) : options_(options), phantom_(options.phantom) {
  cells_.min_unknown_neighbours = options.min_unknown_neighbours;
  cells_.min_free_neighbours = options.min_free_neighbours;
}

bool NearestPlanner::near_frontier(const OccupancyGrid& map, Vec2 p) const {
  const int r = static_cast<int>(std::ceil(options_.goal_check_radius_m / map.resolution()));
  const CellIndex c = map.cell_of(p);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex q{c.x + dx, c.y + dy};
      if (map.contains(q) && live_[map.index(q)]) return true;
    }
  }
  return false;
}

PlannerDecision NearestPlanner::plan(const hphs::PlannerInput& in) {
  hphs::check_input(in, "nearest", /*needs_costmap=*/false, /*needs_scan=*/false);
  const OccupancyGrid& map = *in.map;
  const Vec2 robot = in.pose.position();

  // 1. The frontier cells: hphs-sim's incremental helper, minus phantoms.
  hphs::update_frontier_cells(in, cells_, &generation_, &flags_);
  phantom_.update(map, robot);
  live_ = flags_;
  for (size_t i = 0; i < live_.size(); ++i) {
    if (live_[i] && phantom_.phantom_at(static_cast<int>(i))) live_[i] = 0;
  }

  // 2. What navigation said about our goal (the goal tracker matches its
  // reports by the id it handed the goal over with).
  for (const NavEvent& e : in.events) {
    if (!goal_.about(e)) continue;
    if (e.kind == NavEvent::Kind::kUnreachable || near_frontier(map, goal_.goal())) blacklist_.add(goal_.goal());
    goal_.drop();
  }
  if (goal_.active() && in.time_s - goal_.since_s() > options_.progress_timeout_s) {
    blacklist_.add(goal_.goal());
    goal_.drop();
  }
  if (goal_.active() && in.navigating && near_frontier(map, goal_.goal())) return PlannerDecision::keep();

  // 3. Each group's candidate: its cell nearest to the robot.
  const int w = map.width(), h = map.height();
  const int groups = hphs::group_frontier_cells(live_, w, h, 2, &group_of_, &sizes_);
  std::vector<double> best_d(groups, INFINITY);
  std::vector<Vec2> best_p(groups);
  debug_.frontiers.clear();
  for (int i = 0; i < w * h; ++i) {
    if (!live_[i]) continue;
    const Vec2 p = map.center_of(map.cell_at(i));
    debug_.frontiers.push_back(p);
    const int g = group_of_[i];
    if (sizes_[g] < options_.min_group_cells || blacklist_.near(p, options_.blacklist_radius_m)) continue;
    const double d = hphs::distance(p, robot);
    if (d < best_d[g]) {
      best_d[g] = d;
      best_p[g] = p;
    }
  }

  // 4. The nearest group, unless one almost as near is larger.
  int nearest = -1;
  for (int g = 0; g < groups; ++g) {
    if (std::isfinite(best_d[g]) && (nearest < 0 || best_d[g] < best_d[nearest])) nearest = g;
  }
  if (nearest < 0) {
    debug_.has_target = false;
    goal_.drop();
    return ++idle_cycles_ >= options_.done_confirm_cycles ? PlannerDecision::done() : PlannerDecision::keep();
  }
  int chosen = nearest;
  for (int g = 0; g < groups; ++g) {
    if (best_d[g] <= best_d[nearest] + options_.tie_margin_m && sizes_[g] > sizes_[chosen]) chosen = g;
  }
  idle_cycles_ = 0;
  debug_.has_target = true;
  debug_.target = best_p[chosen];
  return goal_.go(best_p[chosen], in.time_s);
}

}  // namespace nearest
