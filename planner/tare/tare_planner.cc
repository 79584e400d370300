#include "planner/tare/tare_planner.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "planner/common/coverage.h"
#include "planner/common/tour.h"
#include "planner/navigation/costmap.h"
#include "planner/common/frontier_cells.h"

namespace hphs {

namespace {

uint64_t key(CellIndex c) { return cell_key(c); }

bool inside(const Box2& b, Vec2 p) { return p.x >= b.min_x && p.x <= b.max_x && p.y >= b.min_y && p.y <= b.max_y; }

// Line of sight from a (free) to b through cells not mapped occupied; b
// itself may be anything (a wall cell, a frontier cell). Unknown cells do
// not occlude, as in TARE, where only the surfaces seen so far occlude a
// viewpoint's coverage. Through free cells alone, a room seen through a
// slit was visible only along the rays already cast, no viewpoint covered
// its frontier, and it was given up (hazards soak worlds at 0.99 or more:
// 22 of 100 with that rule, 75 with this one and global_exit's horizon
// rule).
bool line_of_sight(const OccupancyGrid& map, CellIndex a, CellIndex b) {
  bool ok = true;
  walk_line(a, b, [&](CellIndex c) {
    if (c == b) return false;
    if (map.state(c) == CellState::kOccupied) {
      ok = false;
      return false;
    }
    return true;
  });
  return ok;
}

}  // namespace

void TarePlanner::observe(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  update_frontier_cells(in, FrontierCellOptions{}, &generation_, &frontier_);
  phantom_.update(map, in.pose.position());
  // Surface seen from within the coverage range: the scan's band returns
  // (with their neighbours: the mapper marks a hit half a cell deeper).
  if (in.scan == nullptr) return;
  const Scan& s = *in.scan;
  for (int k = 0; k < s.columns(); ++k) {
    float r = s.band_range_m[k];
    if (r == Scan::kNoReturn || r > options_.coverage_range_m) continue;
    double a = s.pose.yaw + s.azimuth_rad[k];
    CellIndex c = map.cell_of({s.pose.x + r * std::cos(a), s.pose.y + r * std::sin(a)});
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) covered_.insert(key({c.x + dx, c.y + dy}));
    }
  }
}

std::vector<CellIndex> TarePlanner::targets(const OccupancyGrid& map) const {
  std::vector<CellIndex> out;
  const int w = map.width(), h = map.height();
  std::unordered_set<uint64_t> blocks;
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      int i = y * w + x;
      CellIndex c = map.cell_at(i);
      bool t = live_frontier(i);
      if (!t && map.state_at(i) == CellState::kOccupied) {
        t = borders_free(map, i) && !covered_.count(key(c));
      }
      if (!t || abandoned_.count(key(c))) continue;
      CellIndex b{c.x >> 1, c.y >> 1};
      if (!blocks.insert(key(b)).second) continue;  // one per 2 x 2 block
      Vec2 p = map.center_of(c);
      if (!blacklist_.near(p, options_.blacklist_radius_m)) out.push_back(c);
    }
  }
  return out;
}

bool TarePlanner::take_events(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  bool replan = false;
  for (const NavEvent& e : in.events) {
    if (!goal_.about(e)) continue;
    streak_.record(e, in.time_s);
    if (looking_) {
      looks_.looked(e.kind == NavEvent::Kind::kReached, known_cell_count(map) - known_before_look_);
      looking_ = false;
      goal_.drop();
      replan = true;
      continue;
    }
    if (e.kind == NavEvent::Kind::kUnreachable) {
      blacklist_.add(goal_.goal());
      looks_.add(goal_.goal());
    }
    // What the viewpoint was to cover and still is not: no view of it.
    std::vector<CellIndex> remaining = goal_targets_;
    for (const CellIndex& c : remaining) {
      if (!map.contains(c)) continue;
      bool still = live_frontier(map.index(c)) ||
                   (map.state(c) == CellState::kOccupied && !covered_.count(key(c)));
      if (still && e.kind == NavEvent::Kind::kReached) abandoned_.insert(key(c));
    }
    goal_.drop();
    replan = true;
  }
  return replan;
}

bool TarePlanner::keep_viewpoint(const PlannerInput& in) const {
  const OccupancyGrid& map = *in.map;
  bool left = goal_targets_.empty();
  for (const CellIndex& c : goal_targets_) {
    if (!map.contains(c)) continue;
    left = left || live_frontier(map.index(c)) ||
           (map.state(c) == CellState::kOccupied && !covered_.count(key(c)) && !abandoned_.count(key(c)));
  }
  return left || in.time_s - last_plan_s_ < options_.replan_period_s;
}

double TarePlanner::reach(const Costmap& cm, CellIndex c) const {
  const OccupancyGrid& map = cm.map();
  double best = -1.0;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      CellIndex q{c.x + dx, c.y + dy};
      if (!map.contains(q)) continue;
      double d = search_.settled_distance(cm, q);
      if (d >= 0 && (best < 0 || d < best)) best = d;
    }
  }
  return best;
}

bool TarePlanner::global_exit(const Costmap& cm, const std::vector<CellIndex>& T, const Box2& horizon, Vec2 robot,
                              Vec2* exit) {
  const OccupancyGrid& map = cm.map();
  const double cs = options_.cell_m;
  std::map<std::pair<int, int>, std::vector<int>> by_cell;
  for (size_t i = 0; i < T.size(); ++i) {
    Vec2 p = map.center_of(T[i]);
    by_cell[{static_cast<int>(std::floor(p.x / cs)), static_cast<int>(std::floor(p.y / cs))}].push_back(static_cast<int>(i));
  }
  struct GlobalNode {
    Vec2 p;
    double path;
  };
  std::vector<GlobalNode> nodes;
  debug_.regions.clear();
  debug_.region_states.clear();
  for (const auto& [cell, members] : by_cell) {
    Box2 b{cell.first * cs, cell.second * cs, (cell.first + 1) * cs, (cell.second + 1) * cs};
    bool exploring = static_cast<int>(members.size()) > options_.covered_max_targets;
    debug_.regions.push_back(b);
    debug_.region_states.push_back(exploring ? RegionState::kRemaining : RegionState::kFiltered);
    Vec2 centre{0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)};
    if (!exploring) continue;
    // The subspace's reachable target nearest to its centre stands for it,
    // among its targets outside the horizon (the local level covers those
    // inside). Skipping every subspace whose centre lies in the horizon
    // lost the targets in its part outside: neither level held them, and
    // TARE declared maze soak world 148 done at 57 %.
    int pick = -1;
    double pick_d = 1e18, pick_path = -1;
    for (int m : members) {
      if (inside(horizon, map.center_of(T[m]))) continue;
      double r = reach(cm, T[m]);
      double d = distance(map.center_of(T[m]), centre);
      if (r >= 0 && d < pick_d) {
        pick_d = d;
        pick = m;
        pick_path = r;
      }
    }
    if (pick >= 0) nodes.push_back({map.center_of(T[pick]), pick_path});
  }
  const int g = static_cast<int>(nodes.size());
  std::vector<int> global_order;
  if (g > 0) {
    DistanceMatrix d(g + 1, std::vector<double>(g + 1, 0.0));
    for (int a = 0; a < g; ++a) {
      d[0][a + 1] = d[a + 1][0] = nodes[a].path;
      for (int b = 0; b < g; ++b) d[a + 1][b + 1] = distance(nodes[a].p, nodes[b].p);
    }
    global_order = plan_tour(d);
  }
  const bool has_exit = global_order.size() > 1;
  *exit = has_exit ? nodes[global_order[1] - 1].p : robot;
  return has_exit;
}

TarePlanner::LocalViews TarePlanner::local_views(const Costmap& cm, const std::vector<CellIndex>& T,
                                                 const Box2& horizon) {
  const OccupancyGrid& map = cm.map();
  LocalViews lv;
  for (size_t i = 0; i < T.size(); ++i) {
    if (inside(horizon, map.center_of(T[i]))) lv.local.push_back(static_cast<int>(i));
  }
  const double range = options_.coverage_range_m;
  for (double y = horizon.min_y; y <= horizon.max_y && !lv.local.empty(); y += options_.viewpoint_spacing_m) {
    for (double x = horizon.min_x; x <= horizon.max_x; x += options_.viewpoint_spacing_m) {
      CellIndex c = map.cell_of({x, y});
      // A lattice point in the inflation moves to the nearest traversable
      // cell within half a spacing: a corridor one traversable cell wide
      // falls between lattice points, and what lies past it would be
      // given up as coverable from nowhere.
      if (map.contains(c) && !cm.traversable_at(map.index(c)) &&
          !GridSearch::nearest_traversable(cm, c, 0.5 * options_.viewpoint_spacing_m, &c)) {
        continue;
      }
      if (!map.contains(c) || map.state(c) != CellState::kFree || !cm.traversable_at(map.index(c))) continue;
      double path = search_.settled_distance(cm, c);
      if (path < 0) continue;
      std::vector<int> seen;
      for (int k = 0; k < static_cast<int>(lv.local.size()); ++k) {
        const CellIndex& t = T[lv.local[k]];
        if (distance(map.center_of(t), map.center_of(c)) > range) continue;
        if (line_of_sight(map, c, t)) seen.push_back(k);
      }
      if (static_cast<int>(seen.size()) < options_.min_view_gain) continue;
      lv.views.push_back(map.center_of(c));
      lv.view_path.push_back(path);
      lv.sets.push_back(std::move(seen));
    }
  }
  // Local targets no viewpoint sees are given up: nothing can cover them.
  std::vector<uint8_t> coverable(lv.local.size(), 0);
  for (const auto& set : lv.sets) {
    for (int k : set) coverable[k] = 1;
  }
  for (size_t k = 0; k < lv.local.size(); ++k) {
    if (!coverable[k]) abandoned_.insert(key(T[lv.local[k]]));
  }
  return lv;
}

void TarePlanner::local_tour(const LocalViews& lv, Vec2 robot, bool has_exit, Vec2 exit, std::vector<int>* best_tour,
                             std::vector<int>* best_chosen) {
  double best_len = 1e18;
  for (int round = 0; round < options_.cover_rounds && !lv.sets.empty(); ++round) {
    std::vector<int> chosen = greedy_cover(lv.sets, static_cast<int>(lv.local.size()), options_.min_view_gain, 1.0,
                                           round == 0 ? 1 : options_.top_k, &rng_);
    const int n = static_cast<int>(chosen.size());
    const int end = has_exit ? n + 1 : -1;
    DistanceMatrix d(n + 1 + (has_exit ? 1 : 0), std::vector<double>(n + 1 + (has_exit ? 1 : 0), 0.0));
    auto pos = [&](int k) { return k == 0 ? robot : (k <= n ? lv.views[chosen[k - 1]] : exit); };
    for (int a = 0; a < static_cast<int>(d.size()); ++a) {
      for (int b = 0; b < static_cast<int>(d.size()); ++b) {
        if (a == b) continue;
        if (a == 0 && b >= 1 && b <= n) {
          d[a][b] = lv.view_path[chosen[b - 1]];
        } else if (b == 0 && a >= 1 && a <= n) {
          d[a][b] = lv.view_path[chosen[a - 1]];
        } else {
          d[a][b] = distance(pos(a), pos(b));
        }
      }
    }
    std::vector<int> tour = plan_tour(d, end);
    double len = tour_length(tour, d);
    if (len < best_len) {
      best_len = len;
      *best_tour = tour;
      *best_chosen = chosen;
    }
  }
}

PlannerDecision TarePlanner::plan(const PlannerInput& in) {
  check_input(in, "tare", /*needs_costmap=*/true, /*needs_scan=*/false);
  const OccupancyGrid& map = *in.map;
  const Costmap& cm = *in.costmap;
  observe(in);
  // The viewpoint being driven to is kept until it is reached or what it
  // was chosen for is covered on the way (its tour is then replanned).
  const bool replan = take_events(in);
  if (streak_.exhausted(in.time_s, options_.give_up_after_s)) return PlannerDecision::done();
  if (!replan && goal_.active() && in.navigating && keep_viewpoint(in)) return PlannerDecision::keep();
  last_plan_s_ = in.time_s;

  // Targets: until the robot's own surroundings are mapped there is nothing to judge.
  const Vec2 robot = in.pose.position();
  CellIndex start = map.cell_of(robot);
  if (!map.contains(start) || map.state(start) != CellState::kFree) return PlannerDecision::keep();
  std::vector<CellIndex> T = targets(map);
  debug_.frontiers.clear();
  for (const CellIndex& c : T) debug_.frontiers.push_back(map.center_of(c));
  if (T.empty()) return done_or_look(map, in.costmap, robot, in.time_s);
  // Path distances from the robot over the known free space.
  if (!GridSearch::start_near(cm, robot, &start)) return PlannerDecision::keep();
  search_.dijkstra(cm, start, 1e9, [](CellIndex, double) { return true; }, true);

  // Global level: subspaces, their states and the tour's exit from the horizon.
  const double half = 0.5 * options_.horizon_m;
  const Box2 horizon{robot.x - half, robot.y - half, robot.x + half, robot.y + half};
  Vec2 exit;
  const bool has_exit = global_exit(cm, T, horizon, robot, &exit);

  // Local level: viewpoints in the horizon, what each covers, the best of
  // cover_rounds randomised covers and their tours.
  const LocalViews lv = local_views(cm, T, horizon);
  std::vector<int> best_tour, best_chosen;
  local_tour(lv, robot, has_exit, exit, &best_tour, &best_chosen);

  // Selection: the tour's first viewpoint, else the exit.
  Vec2 goal;
  goal_targets_.clear();
  if (best_tour.size() > 1 && best_tour[1] >= 1 && best_tour[1] <= static_cast<int>(best_chosen.size())) {
    int v = best_chosen[best_tour[1] - 1];
    goal = lv.views[v];
    for (int k : lv.sets[v]) goal_targets_.push_back(T[lv.local[k]]);
  } else if (has_exit) {
    goal = exit;
  } else {
    // Nothing to cover within reach: what is left cannot be reached.
    return done_or_look(map, in.costmap, robot, in.time_s);
  }
  debug_.order.clear();
  debug_.has_target = true;
  debug_.target = goal;
  if (goal_.holds(goal) && in.navigating) return PlannerDecision::keep();
  looking_ = false;
  return goal_.go(goal, in.time_s);
}

PlannerDecision TarePlanner::done_or_look(const OccupancyGrid& map, const Costmap* costmap, Vec2 robot, double t) {
  debug_.has_target = false;
  if (!options_.look_at_unreachable) return PlannerDecision::done();
  // Every frontier left (given up, blacklisted or out of every
  // viewpoint's sight) is a place to look at; the backlog merges its cells
  // into places and forgets the ones it tried. Only frontier cells in a
  // group of min_group_cells count, as for the frontier baseline's goals
  // and TDLE's sweep: every stray cell of before (the unmapped corner of a
  // low box, a hole in a wall seen at a grazing angle) was a look, three
  // of them mapped next to nothing, and the strikes ended the looks before
  // the room behind a slit got its turn (hazards soak worlds).
  const FrontierCellOptions fo;
  group_frontier_cells(frontier_, map.width(), map.height(), fo.group_radius_cells, &group_of_, &group_sizes_);
  const int cells = map.width() * map.height();
  for (int i = 0; i < cells && !looks_.exhausted(); ++i) {
    if (group_of_[i] < 0 || group_sizes_[group_of_[i]] < fo.min_group_cells) continue;
    if (live_frontier(i)) looks_.add(map.center_of(map.cell_at(i)));
  }
  Vec2 p;
  if (!looks_.next(map, robot, &p, costmap)) return PlannerDecision::done();
  looking_ = true;
  goal_targets_.clear();
  known_before_look_ = known_cell_count(map);
  debug_.has_target = true;
  debug_.target = p;
  return goal_.look_at(p, t);
}

}  // namespace hphs
