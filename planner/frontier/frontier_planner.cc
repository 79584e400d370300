#include "planner/frontier/frontier_planner.h"

#include <algorithm>

namespace hphs {

bool FrontierPlanner::goal_still_frontier(const OccupancyGrid& map) const {
  CellIndex c = map.cell_of(goal_.goal());
  int r = static_cast<int>(options_.goal_check_radius_m / map.resolution());
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      CellIndex q{c.x + dx, c.y + dy};
      if (map.contains(q) && live_[map.index(q)]) return true;
    }
  }
  return false;
}

PlannerDecision FrontierPlanner::plan(const PlannerInput& in) {
  check_input(in, "frontier", /*needs_costmap=*/true, /*needs_scan=*/false);
  const OccupancyGrid& map = *in.map;
  // Incremental detection: only around what changed.
  update_frontier_cells(in, options_, &generation_, &flags_);
  phantom_.update(map, in.pose.position());
  live_ = flags_;
  for (size_t i = 0; i < live_.size(); ++i) {
    if (live_[i] && phantom_.phantom_at(static_cast<int>(i))) live_[i] = 0;
  }

  for (const NavEvent& e : in.events) {
    if (!goal_.about(e)) continue;
    // Reached but still a frontier (seen from there, nothing more to gain),
    // or unreachable: never again.
    if (e.kind == NavEvent::Kind::kUnreachable || goal_still_frontier(map)) {
      blacklist_.add(goal_.goal());
    }
    goal_.drop();
  }
  if (goal_.active() && in.time_s - goal_.since_s() > options_.progress_timeout_s) {
    blacklist_.add(goal_.goal());
    goal_.drop();
  }
  if (goal_.active() && in.navigating && goal_still_frontier(map)) return PlannerDecision::keep();

  // Group the frontier cells.
  const int w = map.width(), h = map.height();
  std::vector<int> sizes;
  group_frontier_cells(live_, w, h, options_.group_radius_cells, &group_of_, &sizes);
  debug_.frontiers.clear();
  for (int i = 0; i < w * h; ++i) {
    if (live_[i]) debug_.frontiers.push_back(map.center_of(map.cell_at(i)));
  }

  // The nearest admissible frontier cell by path distance.
  CellIndex start = map.cell_of(in.pose.position());
  const Costmap& cm = *in.costmap;
  // Until the robot's own surroundings are mapped there is nothing to judge.
  if (!map.contains(start) || map.state(start) != CellState::kFree) return PlannerDecision::keep();
  if (!cm.clear_at(map.index(start)) && !GridSearch::nearest_traversable(cm, start, 1.0, &start)) {
    return PlannerDecision::keep();  // boxed in by inflation: let recovery act
  }
  bool found = false, look = false;
  Vec2 goal;
  search_.dijkstra(cm, start, 1e9, [&](CellIndex c, double) {
    int i = map.index(c);
    if (!live_[i] || sizes[group_of_[i]] < options_.min_group_cells) return true;
    Vec2 p = map.center_of(c);
    if (blacklisted(p)) return true;
    goal = p;
    found = true;
    return false;
  });
  if (!found) {
    // No path reaches a frontier. Either the robot is wedged in a pocket of
    // the inflation (it grazed into a narrow spot), or what is left lies
    // behind openings narrower than the robot: neither is the end of the
    // exploration. Aim at the nearest frontier cell in a straight line;
    // navigation's recovery frees a wedged robot, and a goal no path
    // reaches is looked at from a view point. Blacklisting ends this when
    // neither helps.
    double best = 1e18;
    for (size_t i = 0; i < live_.size(); ++i) {
      if (!live_[i] || sizes[group_of_[i]] < options_.min_group_cells) continue;
      Vec2 p = map.center_of(map.cell_at(static_cast<int>(i)));
      if (blacklisted(p)) continue;
      double d = distance(p, in.pose.position());
      if (d < best) {
        best = d;
        goal = p;
        found = true;
        look = true;
      }
    }
  }
  if (!found) {
    // Confirmed over a few cycles: the edge of the mapped area is speckled
    // while its cells collect their second miss, and one scan can leave it
    // without a group big enough.
    debug_.has_target = false;
    goal_.drop();
    if (++idle_cycles_ >= options_.done_confirm_cycles) return PlannerDecision::done();
    return PlannerDecision::keep();
  }
  idle_cycles_ = 0;
  debug_.has_target = true;
  debug_.target = goal;
  return look ? goal_.look_at(goal, in.time_s) : goal_.go(goal, in.time_s);
}

}  // namespace hphs
