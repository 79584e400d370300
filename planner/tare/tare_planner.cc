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

// Line of sight from a (free) to b through free cells; b itself may be
// anything (a wall cell, a frontier cell).
bool line_of_sight(const OccupancyGrid& map, CellIndex a, CellIndex b) {
  bool ok = true;
  walk_line(a, b, [&](CellIndex c) {
    if (c == b) return false;
    if (map.state(c) != CellState::kFree) {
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
        bool borders_free = map.state_at(i - 1) == CellState::kFree || map.state_at(i + 1) == CellState::kFree ||
                            map.state_at(i - w) == CellState::kFree || map.state_at(i + w) == CellState::kFree;
        t = borders_free && !covered_.count(key(c));
      }
      if (!t || abandoned_.count(key(c))) continue;
      CellIndex b{c.x >> 1, c.y >> 1};
      if (!blocks.insert(key(b)).second) continue;  // one per 2 x 2 block
      Vec2 p = map.center_of(c);
      bool black = false;
      for (const Vec2& q : blacklist_) black = black || distance(p, q) < options_.blacklist_radius_m;
      if (!black) out.push_back(c);
    }
  }
  return out;
}

PlannerDecision TarePlanner::plan(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  const Costmap& cm = *in.costmap;
  observe(in);
  bool replan = false;
  for (const NavEvent& e : in.events) {
    if (!has_goal_ || distance(e.goal, goal_) > 1e-9) continue;
    if (looking_) {
      looks_.looked(e.kind == NavEvent::Kind::kReached, known_cell_count(map) - known_before_look_);
      looking_ = has_goal_ = false;
      replan = true;
      continue;
    }
    if (e.kind == NavEvent::Kind::kUnreachable) {
      blacklist_.push_back(goal_);
      looks_.add(goal_);
    }
    // What the viewpoint was to cover and still is not: no view of it.
    std::vector<CellIndex> remaining = goal_targets_;
    for (const CellIndex& c : remaining) {
      if (!map.contains(c)) continue;
      bool still = live_frontier(map.index(c)) ||
                   (map.state(c) == CellState::kOccupied && !covered_.count(key(c)));
      if (still && e.kind == NavEvent::Kind::kReached) abandoned_.insert(key(c));
    }
    has_goal_ = false;
    replan = true;
  }
  // The viewpoint being driven to is kept until it is reached or what it
  // was chosen for is covered on the way (its tour is then replanned).
  if (!replan && has_goal_ && in.navigating) {
    bool left = goal_targets_.empty();
    for (const CellIndex& c : goal_targets_) {
      if (!map.contains(c)) continue;
      left = left || live_frontier(map.index(c)) ||
             (map.state(c) == CellState::kOccupied && !covered_.count(key(c)) && !abandoned_.count(key(c)));
    }
    if (left || in.time_s - last_plan_s_ < options_.replan_period_s) return PlannerDecision::keep();
  }
  last_plan_s_ = in.time_s;

  // Until the robot's own surroundings are mapped there is nothing to judge.
  const Vec2 robot = in.pose.position();
  CellIndex start = map.cell_of(robot);
  if (!map.contains(start) || map.state(start) != CellState::kFree) return PlannerDecision::keep();
  std::vector<CellIndex> T = targets(map);
  debug_.frontiers.clear();
  for (const CellIndex& c : T) debug_.frontiers.push_back(map.center_of(c));
  if (T.empty()) return done_or_look(map, robot);
  // Path distances from the robot over the known free space.
  if (!cm.clear_at(map.index(start)) && !GridSearch::nearest_traversable(cm, start, 1.0, &start)) {
    return PlannerDecision::keep();
  }
  search_.dijkstra(cm, start, 1e9, [](CellIndex, double) { return true; }, true);
  // A target's path distance: that of a settled free cell next to it.
  auto reach = [&](CellIndex c) {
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
  };

  // Global level: subspaces and their states.
  const double cs = options_.cell_m;
  const double half = 0.5 * options_.horizon_m;
  Box2 horizon{robot.x - half, robot.y - half, robot.x + half, robot.y + half};
  auto inside = [&](Vec2 p) { return p.x >= horizon.min_x && p.x <= horizon.max_x && p.y >= horizon.min_y && p.y <= horizon.max_y; };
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
    debug_.region_states.push_back(exploring ? 1 : 0);
    Vec2 centre{0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)};
    if (!exploring || inside(centre)) continue;
    // The subspace's reachable target nearest to its centre stands for it.
    int pick = -1;
    double pick_d = 1e18, pick_path = -1;
    for (int m : members) {
      double r = reach(T[m]);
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
  const Vec2 exit = has_exit ? nodes[global_order[1] - 1].p : robot;

  // Local level: viewpoints in the horizon and what each covers.
  std::vector<int> local;
  for (size_t i = 0; i < T.size(); ++i) {
    if (inside(map.center_of(T[i]))) local.push_back(static_cast<int>(i));
  }
  std::vector<Vec2> views;
  std::vector<double> view_path;
  std::vector<std::vector<int>> sets;
  const double range = options_.coverage_range_m;
  for (double y = horizon.min_y; y <= horizon.max_y && !local.empty(); y += options_.viewpoint_spacing_m) {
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
      for (int k = 0; k < static_cast<int>(local.size()); ++k) {
        const CellIndex& t = T[local[k]];
        if (distance(map.center_of(t), map.center_of(c)) > range) continue;
        if (line_of_sight(map, c, t)) seen.push_back(k);
      }
      if (static_cast<int>(seen.size()) < options_.min_view_gain) continue;
      views.push_back(map.center_of(c));
      view_path.push_back(path);
      sets.push_back(std::move(seen));
    }
  }
  // Local targets no viewpoint sees are given up: nothing can cover them.
  std::vector<uint8_t> coverable(local.size(), 0);
  for (const auto& s : sets) {
    for (int k : s) coverable[k] = 1;
  }
  for (size_t k = 0; k < local.size(); ++k) {
    if (!coverable[k]) abandoned_.insert(key(T[local[k]]));
  }

  std::vector<int> best_tour;
  std::vector<int> best_chosen;
  double best_len = 1e18;
  for (int round = 0; round < options_.cover_rounds && !sets.empty(); ++round) {
    std::vector<int> chosen = greedy_cover(sets, static_cast<int>(local.size()), options_.min_view_gain, 1.0,
                                           round == 0 ? 1 : options_.top_k, &rng_);
    const int n = static_cast<int>(chosen.size());
    const int end = has_exit ? n + 1 : -1;
    DistanceMatrix d(n + 1 + (has_exit ? 1 : 0), std::vector<double>(n + 1 + (has_exit ? 1 : 0), 0.0));
    auto pos = [&](int k) { return k == 0 ? robot : (k <= n ? views[chosen[k - 1]] : exit); };
    for (int a = 0; a < static_cast<int>(d.size()); ++a) {
      for (int b = 0; b < static_cast<int>(d.size()); ++b) {
        if (a == b) continue;
        if (a == 0 && b >= 1 && b <= n) {
          d[a][b] = view_path[chosen[b - 1]];
        } else if (b == 0 && a >= 1 && a <= n) {
          d[a][b] = view_path[chosen[a - 1]];
        } else {
          d[a][b] = distance(pos(a), pos(b));
        }
      }
    }
    std::vector<int> tour = plan_tour(d, end);
    double len = tour_length(tour, d);
    if (len < best_len) {
      best_len = len;
      best_tour = tour;
      best_chosen = chosen;
    }
  }
  Vec2 goal;
  goal_targets_.clear();
  if (best_tour.size() > 1 && best_tour[1] >= 1 && best_tour[1] <= static_cast<int>(best_chosen.size())) {
    int v = best_chosen[best_tour[1] - 1];
    goal = views[v];
    for (int k : sets[v]) goal_targets_.push_back(T[local[k]]);
  } else if (has_exit) {
    goal = exit;
  } else {
    // Nothing to cover within reach: what is left cannot be reached.
    return done_or_look(map, robot);
  }
  debug_.order.clear();
  debug_.has_target = true;
  debug_.target = goal;
  if (has_goal_ && in.navigating && distance(goal, goal_) < 1e-9) return PlannerDecision::keep();
  has_goal_ = true;
  looking_ = false;
  goal_ = goal;
  return PlannerDecision::go(goal);
}

PlannerDecision TarePlanner::done_or_look(const OccupancyGrid& map, Vec2 robot) {
  debug_.has_target = false;
  if (!options_.look_at_unreachable) return PlannerDecision::done();
  // Every frontier cell left (given up, blacklisted or out of every
  // viewpoint's sight) is a place to look at; the backlog merges them
  // into places and forgets the ones it tried.
  const int cells = map.width() * map.height();
  for (int i = 0; i < cells && !looks_.exhausted(); ++i) {
    if (live_frontier(i)) looks_.add(map.center_of(map.cell_at(i)));
  }
  Vec2 p;
  if (!looks_.next(map, robot, &p)) return PlannerDecision::done();
  looking_ = has_goal_ = true;
  goal_ = p;
  goal_targets_.clear();
  known_before_look_ = known_cell_count(map);
  debug_.has_target = true;
  debug_.target = p;
  return PlannerDecision::look_at(p);
}

}  // namespace hphs
