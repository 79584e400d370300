#include "planner/frontier/frontier_planner.h"

#include <algorithm>

#include "planner/common/look_backlog.h"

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

// Detection: the dense frontier cells, kept incrementally around what
// changed, less the phantoms.
void FrontierPlanner::detect(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  update_frontier_cells(in, options_, &generation_, &flags_);
  phantom_.update(map, in.pose.position());
  live_ = flags_;
  // A dense cell has free neighbours: only the known box and its rim can
  // hold one (a pass over the whole window was a tenth of a run).
  int x0, y0, x1, y1;
  if (!known_.update(in) || !known_.local_box(map, 1, 0, &x0, &y0, &x1, &y1)) return;
  const int w = map.width();
  for (int y = y0; y <= y1; ++y) {
    for_each_flagged(flags_, y * w + x0, y * w + x1 + 1, [&](int i) {
      if (phantom_.phantom_at(i)) live_[i] = 0;
    });
  }
}

// Events: a goal reached while still a frontier (seen from there, nothing
// more to gain), found unreachable, or held too long is never chosen again.
void FrontierPlanner::review_goal(const PlannerInput& in) {
  for (const NavEvent& e : in.events) {
    if (!goal_.about(e)) continue;
    streak_.record(e, in.time_s);
    const bool mapped_a_wedge =
        looking_ && known_cell_count(*in.map) - known_before_look_ >= options_.look_min_gain_cells;
    if (e.kind == NavEvent::Kind::kUnreachable || (goal_still_frontier(*in.map) && !mapped_a_wedge)) {
      blacklist_.add(goal_.goal());
    }
    goal_.drop();
    looking_ = false;
  }
  if (goal_.active() && in.time_s - goal_.since_s() > options_.progress_timeout_s) {
    blacklist_.add(goal_.goal());
    goal_.drop();
  }
}

// Grouping: the live cells into groups, their sizes into sizes_.
void FrontierPlanner::group(const OccupancyGrid& map) {
  const int w = map.width(), h = map.height();
  group_frontier_cells(live_, w, h, options_.group_radius_cells, &group_of_, &sizes_);
  debug_.frontiers.clear();
  for (int i = 0; i < w * h; ++i) {
    if (live_[i]) debug_.frontiers.push_back(map.center_of(map.cell_at(i)));
  }
}

bool FrontierPlanner::admissible(const OccupancyGrid& map, int i) const {
  return live_[i] && (sizes_[group_of_[i]] >= options_.min_group_cells || (!open_.empty() && open_[i])) &&
         !blacklisted(map.center_of(map.cell_at(i)));
}

// Selection: the admissible frontier cell nearest by path distance (Yamauchi).
// After a search that found none, a breadth-first pass over the same steps
// (GridSearch::reachable) asks first whether any admissible cell is
// reachable at all: when none is (what is left lies behind gaps narrower
// than the robot), Dijkstra would settle every cell the robot can reach,
// the unknown ones included, before saying so; the flood without a heap
// costs a fraction of that. The answer is the search's either way.
std::optional<Vec2> FrontierPlanner::nearest_by_path(const Costmap& cm, CellIndex start) {
  const OccupancyGrid& map = cm.map();
  std::optional<Vec2> goal;
  if (last_search_failed_) {
    bool any = false;
    search_.reachable(cm, start, [&](CellIndex c) {
      any = admissible(map, map.index(c));
      return !any;
    });
    if (!any) return goal;
  }
  search_.dijkstra(cm, start, 1e9, [&](CellIndex c, double) {
    if (!admissible(map, map.index(c))) return true;
    goal = map.center_of(c);
    return false;
  });
  last_search_failed_ = !goal;
  return goal;
}

// The admissible frontier cell nearest in a straight line, for when no path
// reaches one. Either the robot is wedged in a pocket of the inflation (it
// grazed into a narrow spot), or what is left lies behind openings narrower
// than the robot: neither is the end of the exploration. Navigation's
// recovery frees a wedged robot, and a goal no path reaches is looked at
// from a view point. Blacklisting ends this when neither helps.
std::optional<Vec2> FrontierPlanner::nearest_in_line(const OccupancyGrid& map, Vec2 robot) const {
  std::optional<Vec2> goal;
  double best = 1e18;
  for (size_t i = 0; i < live_.size(); ++i) {
    if (!admissible(map, static_cast<int>(i))) continue;
    const Vec2 p = map.center_of(map.cell_at(static_cast<int>(i)));
    const double d = distance(p, robot);
    if (d < best) {
      best = d;
      goal = p;
    }
  }
  return goal;
}

PlannerDecision FrontierPlanner::plan(const PlannerInput& in) {
  check_input(in, "frontier", /*needs_costmap=*/true, /*needs_scan=*/false);
  const OccupancyGrid& map = *in.map;
  detect(in);
  review_goal(in);
  if (streak_.exhausted(in.time_s, options_.give_up_after_s)) return PlannerDecision::done();
  if (goal_.active() && in.navigating && goal_still_frontier(map)) return PlannerDecision::keep();
  group(map);

  CellIndex start = map.cell_of(in.pose.position());
  const Costmap& cm = *in.costmap;
  // Until the robot's own surroundings are mapped there is nothing to judge.
  if (!map.contains(start) || map.state(start) != CellState::kFree) return PlannerDecision::keep();
  if (!GridSearch::start_near(cm, in.pose.position(), &start)) {
    return PlannerDecision::keep();  // boxed in by inflation: let recovery act
  }
  std::optional<Vec2> goal = nearest_by_path(cm, start);
  bool look = !goal;
  if (!goal) goal = nearest_in_line(map, in.pose.position());
  if (!goal && options_.open_edge_min_cells > 0) {
    // The last search before done: live cells in a big-enough group of
    // open edge cells join the candidates.
    mark_open_edge_groups(map, live_, options_.group_radius_cells, options_.open_edge_min_cells, &open_);
    goal = nearest_by_path(cm, start);
    look = !goal;
    if (!goal) goal = nearest_in_line(map, in.pose.position());
    open_.clear();
  }
  if (!goal) {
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
  debug_.target = *goal;
  if (!look) {
    looking_ = false;
    return goal_.go(*goal, in.time_s);
  }
  if (!looking_ || !goal_.holds(*goal)) known_before_look_ = known_cell_count(map);
  looking_ = true;
  return goal_.look_at(*goal, in.time_s);
}

}  // namespace hphs
