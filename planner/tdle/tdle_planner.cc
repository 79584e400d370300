#include "planner/tdle/tdle_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planner/common/dtw.h"
#include "planner/common/look_backlog.h"
#include "planner/navigation/costmap.h"
#include "planner/common/frontier_cells.h"

namespace hphs {

double tdle_order_score(const std::vector<int>& order, const TdleRegionOrderInput& in) {
  if (order.empty()) return 0.0;
  std::vector<Vec2> seq;
  for (int k : order) seq.push_back(in.indices[k]);
  const double n = static_cast<double>(seq.size()), m = static_cast<double>(in.previous.size());
  double L = 0.0;
  for (size_t i = 1; i < seq.size(); ++i) {
    Vec2 d = seq[i] - seq[i - 1];
    L += d.x * d.x + d.y * d.y;
  }
  Vec2 c0 = in.centres[order[0]];
  double l1 = std::fabs(c0.x - in.robot.x) + std::fabs(c0.y - in.robot.y);
  return 7.0 * std::exp(-dtw(seq, in.previous) / (n + m)) - L / (n + 1.0) - 2.0 * l1;
}

std::vector<int> tdle_order(const TdleRegionOrderInput& in, int exact_below) {
  const int n = static_cast<int>(in.centres.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n < 2) return order;
  if (n < exact_below) {
    std::vector<int> best = order;
    double best_score = tdle_order_score(order, in);
    while (std::next_permutation(order.begin(), order.end())) {
      double s = tdle_order_score(order, in);
      if (s > best_score) {
        best_score = s;
        best = order;
      }
    }
    return best;
  }
  // Nearest neighbour by L1 distance, from the robot.
  std::vector<int> out;
  std::vector<bool> used(n, false);
  Vec2 at = in.robot;
  for (int k = 0; k < n; ++k) {
    int pick = -1;
    double best = 1e18;
    for (int j = 0; j < n; ++j) {
      double d = std::fabs(in.centres[j].x - at.x) + std::fabs(in.centres[j].y - at.y);
      if (!used[j] && d < best) {
        best = d;
        pick = j;
      }
    }
    used[pick] = true;
    out.push_back(pick);
    at = in.centres[pick];
  }
  return out;
}

int tdle_edge(const OccupancyGrid& map, Vec2 a, Vec2 b) {
  int result = 2;
  walk_line(map.cell_of(a), map.cell_of(b), [&](CellIndex c) {
    CellState s = map.state(c);
    if (s == CellState::kOccupied) {
      result = 0;
      return false;
    }
    if (s == CellState::kUnknown) result = 1;  // keep walking: an obstacle behind still rejects
    return true;
  });
  return result;
}

void TdlePlanner::add_point(Vec2 p) {
  if (blacklist_.near(p, options_.blacklist_radius_m)) return;
  for (const Vec2& q : points_) {
    if (distance(p, q) < options_.min_spacing_m) return;
  }
  points_.push_back(p);
  if (static_cast<int>(points_.size()) > options_.max_points) points_.erase(points_.begin());
}

namespace {
uint64_t bucket_key(int bx, int by) { return cell_key({bx, by}); }
int bucket(double v) { return static_cast<int>(std::floor(v)); }  // 1 m buckets
}  // namespace

void TdlePlanner::Tree::reset(Vec2 root) {
  nodes.clear();
  buckets.clear();
  add(root);
}

void TdlePlanner::Tree::add(Vec2 p) {
  buckets[bucket_key(bucket(p.x), bucket(p.y))].push_back(static_cast<int>(nodes.size()));
  nodes.push_back(p);
}

size_t TdlePlanner::Tree::nearest(Vec2 p) const {
  // Rings of buckets outward until the ring is farther than the best node;
  // a ring's buckets are its perimeter's, and a bucket whose every point
  // lies farther than the best so far is not opened. The least distance,
  // ties to the lowest index: the same node whatever order buckets come in.
  const int bx = bucket(p.x), by = bucket(p.y);
  size_t best = 0;
  double best_d = 1e18;
  auto visit = [&](int cx, int cy) {
    // The bucket's nearest point to p is at least this far (1 m buckets;
    // a hair less, so that a tie at the bucket's edge is still opened).
    const double gx = std::max({cx - p.x, p.x - (cx + 1), 0.0}), gy = std::max({cy - p.y, p.y - (cy + 1), 0.0});
    if (std::max(gx, gy) - 1e-9 > best_d) return;
    auto it = buckets.find(bucket_key(cx, cy));
    if (it == buckets.end()) return;
    for (int i : it->second) {
      double d = distance(nodes[i], p);
      if (d < best_d || (d == best_d && static_cast<size_t>(i) < best)) {
        best_d = d;
        best = static_cast<size_t>(i);
      }
    }
  };
  for (int ring = 0;; ++ring) {
    if (ring == 0) {
      visit(bx, by);
    } else {
      for (int dx = -ring; dx <= ring; ++dx) {
        visit(bx + dx, by - ring);
        visit(bx + dx, by + ring);
      }
      for (int dy = -ring + 1; dy <= ring - 1; ++dy) {
        visit(bx - ring, by + dy);
        visit(bx + ring, by + dy);
      }
    }
    // Every node in a farther ring is at least `ring` metres away.
    if (best_d <= ring || ring > 4096) return best;
  }
}

void TdlePlanner::grow(Tree* tree, const OccupancyGrid& map, const Box2& box, bool local, Vec2 robot) {
  std::uniform_real_distribution<double> ux(box.min_x, box.max_x), uy(box.min_y, box.max_y);
  Vec2 sample{ux(rng_), uy(rng_)};
  Vec2 from = tree->nodes[tree->nearest(sample)];
  double best = distance(from, sample);
  if (best < 1e-9) return;
  Vec2 to = best <= options_.stride_m ? sample : from + (options_.stride_m / best) * (sample - from);
  int edge = tdle_edge(map, from, to);
  if (edge == 0) return;
  if (edge == 1) {
    add_point(to);
    if (local) tree->reset(robot);  // the local tree restarts at the robot
    return;
  }
  tree->add(to);
}

bool TdlePlanner::keep_point(const OccupancyGrid& map, const Costmap& costmap, Vec2 p) const {
  CellIndex c = map.cell_of(p);
  if (map.contains(c)) {
    int i = map.index(c);
    if (map.state_at(i) == CellState::kOccupied) return false;
    if (costmap.lethal_at(i)) return false;  // next to an obstacle, known or not
    if (costmap.extra_cost_at(i) > options_.max_extra_cost) return false;
  }
  // The shared rule: nothing repeated looks could see into.
  if (phantom_.phantom_point(map, p, 0.3)) return false;
  // Information check: enough unknown cells among the samples around it.
  const int k = options_.info_samples / 2, step = options_.info_spacing_cells;
  int unknown = 0;
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      unknown += map.state({c.x + dx * step, c.y + dy * step}) == CellState::kUnknown;
    }
  }
  return unknown >= options_.min_unknown_samples;
}

void TdlePlanner::group_sweep_cells(const OccupancyGrid& map) {
  group_frontier_cells(frontier_cells_, map.width(), map.height(), options_.sweep_cells.group_radius_cells,
                       &sweep_group_of_, &sweep_sizes_);
}

bool TdlePlanner::in_sweep_group(const OccupancyGrid& map, int i) const {
  if (!frontier_cells_[i] || sweep_sizes_[sweep_group_of_[i]] < options_.sweep_cells.min_group_cells) return false;
  // Not keep_point's inflation and information filters: what the trees
  // missed lies in pockets and behind slits, where navigation snaps the
  // goal to a free cell or looks at it from a view point.
  return !phantom_.phantom_point(map, map.center_of(map.cell_at(i)), 0.3);
}

bool TdlePlanner::sweepable(const OccupancyGrid& map, int i) const {
  if (!in_sweep_group(map, i)) return false;
  // Not the blacklist of the trees' points: a point no path reached was
  // never looked at, and behind a slit that is the whole room.
  const Vec2 p = map.center_of(map.cell_at(i));
  return !std::any_of(swept_.begin(), swept_.end(),
                      [&](Vec2 q) { return distance(p, q) < options_.blacklist_radius_m; });
}

bool TdlePlanner::region_has_frontier(const OccupancyGrid& map, const Box2& region) {
  group_sweep_cells(map);
  const CellIndex lo = map.cell_of({region.min_x, region.min_y}), hi = map.cell_of({region.max_x, region.max_y});
  for (int y = std::max(lo.y, map.origin_y()); y <= std::min(hi.y, map.origin_y() + map.height() - 1); ++y) {
    for (int x = std::max(lo.x, map.origin_x()); x <= std::min(hi.x, map.origin_x() + map.width() - 1); ++x) {
      if (in_sweep_group(map, map.index({x, y}))) return true;
    }
  }
  return false;
}

bool TdlePlanner::sweep_frontier_cells(const PlannerInput& in, Vec2* out) {
  const OccupancyGrid& map = *in.map;
  group_sweep_cells(map);
  // The nearest by path (Yamauchi, as the frontier baseline): the nearest
  // in a straight line is as often behind the wall beside the robot.
  const Costmap& cm = *in.costmap;
  CellIndex start;
  bool found = false;
  if (GridSearch::start_near(cm, in.pose.position(), &start)) {
    search_.dijkstra(cm, start, 1e9, [&](CellIndex c, double) {
      if (!sweepable(map, map.index(c))) return true;
      *out = map.center_of(c);
      found = true;
      return false;
    });
  }
  if (found) return true;
  // No path reaches one: the nearest in a straight line, to be looked at.
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < frontier_cells_.size(); ++i) {
    if (!frontier_cells_[i]) continue;
    const Vec2 p = map.center_of(map.cell_at(static_cast<int>(i)));
    const double d = distance(p, in.pose.position());
    if (d >= best || !sweepable(map, static_cast<int>(i))) continue;
    best = d;
    *out = p;
  }
  return std::isfinite(best);
}

bool TdlePlanner::swept(Vec2 p) const {
  return std::any_of(swept_.begin(), swept_.end(), [&](Vec2 q) { return same_point(q, p); });
}

void TdlePlanner::grow_trees(const OccupancyGrid& map, const Box2& box, Vec2 robot, double t) {
  // Grow both trees by the iterations this much simulated time allows.
  iteration_credit_ += options_.iterations_per_s * (t - last_time_);
  last_time_ = t;
  for (; iteration_credit_ >= 1.0; iteration_credit_ -= 1.0) {
    grow(&global_tree_, map, box, false, robot);
    grow(&local_tree_, map, box, true, robot);
  }

}

namespace {
// The cell at p, or one of its 8 neighbours, is free beside unknown.
bool still_open(const OccupancyGrid& map, Vec2 p) {
  const CellIndex c = map.cell_of(p);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (borders_unknown(map, {c.x + dx, c.y + dy})) return true;
    }
  }
  return false;
}
}  // namespace

void TdlePlanner::take_events(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  for (const NavEvent& e : in.events) {
    if (!goal_.about(e)) continue;
    streak_.record(e, in.time_s);
    const Vec2 goal = goal_.goal();
    if (swept(goal)) {
      // A sweep's point is tried once (swept_ keeps it from the next
      // sweeps): reached (or looked at) or not, the sweep will name what
      // is still left. A try reached that mapped next to nothing and left
      // its cell open is a strike (a sliver no view resolves), one that
      // mapped more ends the run of strikes; after max_sweep_strikes in a
      // row the sweeps stop. A try that resolved its cell is no strike,
      // however small (a pocket behind a low obstacle is part of the
      // map), and neither is one no path nor view point reached: it cost
      // nothing (as the look backlog's).
      const int gain = known_cell_count(map) - sweep_known_before_;
      if (gain >= options_.sweep_min_gain_cells) {
        sweep_strikes_ = 0;
      } else if (e.kind == NavEvent::Kind::kReached && still_open(map, goal)) {
        ++sweep_strikes_;
      }
      points_.erase(std::remove_if(points_.begin(), points_.end(), [&](Vec2 p) { return same_point(p, goal); }),
                    points_.end());
      goal_.drop();
      continue;
    }
    // Unreachable: never again. Reached while it still looks like a
    // frontier: dropped, and never again the second time (an unknown
    // pocket no view reaches), so a doorway seen badly once stays open.
    if (e.kind == NavEvent::Kind::kUnreachable) {
      blacklist_.add(goal);
      unreached_.add(goal);
    } else if (keep_point(map, *in.costmap, goal)) {
      bool again = std::any_of(reached_.begin(), reached_.end(),
                               [&](Vec2 q) { return distance(q, goal) < options_.blacklist_radius_m; });
      if (again) blacklist_.add(goal);
      reached_.push_back(goal);
      points_.erase(std::remove_if(points_.begin(), points_.end(),
                                   [&](Vec2 p) { return same_point(p, goal); }),
                    points_.end());
    }
    goal_.drop();
  }
}


void TdlePlanner::filter_points(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  const Costmap& cm = *in.costmap;
  points_.erase(std::remove_if(points_.begin(), points_.end(),
                               [&](Vec2 p) {
                                 // A swept point is a frontier cell (unknown, beside free
                                 // cells): kept until it or its neighbourhood is mapped, so
                                 // that navigation's report on it is taken.
                                 if (swept(p)) return !still_open(map, p);
                                 if (blacklist_.near(p, options_.blacklist_radius_m)) return true;
                                 return !keep_point(map, cm, p);
                               }),
                points_.end());
}

void TdlePlanner::drop_unreachable(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  const Costmap& cm = *in.costmap;
  auto known_reachable = [&](Vec2 p) {
    return std::any_of(reachable_.begin(), reachable_.end(), [&](Vec2 q) { return same_point(p, q); });
  };
  // The cells of the points not checked yet (swept points are looked at,
  // not reached: they are exempt).
  std::unordered_map<int, int> pending;  // cell -> points on it
  for (const Vec2& p : points_) {
    if (swept(p) || known_reachable(p)) continue;
    const CellIndex c = map.cell_of(p);
    if (map.contains(c)) ++pending[map.index(c)];
  }
  if (pending.empty()) return;
  CellIndex start;
  if (!GridSearch::start_near(cm, in.pose.position(), &start)) {
    return;  // boxed in by inflation: judge once recovery has freed the robot
  }
  size_t left = pending.size();
  search_.reachable(cm, start, [&](CellIndex c) {
    auto it = pending.find(map.index(c));
    if (it == pending.end()) return true;
    pending.erase(it);
    return --left > 0;
  });
  points_.erase(std::remove_if(points_.begin(), points_.end(),
                               [&](Vec2 p) {
                                 if (swept(p) || known_reachable(p)) return false;
                                 const CellIndex c = map.cell_of(p);
                                 if (map.contains(c) && pending.count(map.index(c)) == 0) {
                                   reachable_.push_back(p);
                                   return false;
                                 }
                                 blacklist_.add(p);
                                 unreached_.add(p);
                                 return true;
                               }),
                points_.end());
  if (reachable_.size() > 4 * static_cast<size_t>(options_.max_points)) {
    // Forget the points no longer held.
    reachable_.erase(std::remove_if(reachable_.begin(), reachable_.end(),
                                    [&](Vec2 q) {
                                      return std::none_of(points_.begin(), points_.end(),
                                                          [&](Vec2 p) { return same_point(p, q); });
                                    }),
                     reachable_.end());
  }
}

void TdlePlanner::sweep_if_idle(const PlannerInput& in) {
  if (points_.empty() && in.time_s - last_found_s_ >= options_.idle_done_s &&
      sweep_strikes_ < options_.max_sweep_strikes) {
    // Before the exploration is declared done, a sweep of the map's
    // frontier cells: random trees can miss a corridor for idle_done_s,
    // and "done" must not depend on the sampling's luck. The cell
    // sweep_frontier_cells names becomes a frontier point.
    Vec2 p;
    if (sweep_frontier_cells(in, &p) || unreached_.next(*in.map, in.pose.position(), &p, in.costmap)) {
      points_.push_back(p);
      swept_.push_back(p);
    }
  }
}

TdlePlanner::RegionGrid TdlePlanner::region_grid(const Box2& box) const {
  const int g = options_.region_cells;
  return {box, g, (box.max_x - box.min_x) / g, (box.max_y - box.min_y) / g};
}

void TdlePlanner::order_regions(const OccupancyGrid& map, const RegionGrid& grid, Vec2 robot, int* region,
                                Vec2* toward) {
  const int g = grid.g;
  std::vector<int> count(g * g, 0);
  for (const Vec2& p : points_) ++count[grid.region_of(p)];
  TdleRegionOrderInput ord;
  ord.robot = robot;
  ord.previous = previous_order_;
  std::vector<int> ids;
  debug_.regions.clear();
  debug_.region_states.assign(g * g, RegionState::kFiltered);
  for (int r = 0; r < g * g; ++r) {
    int cx = r % g, cy = r / g;
    const Box2 rb = grid.box_of(r);
    debug_.regions.push_back(rb);
    bool take = count[r] >= options_.region_min_points;
    if (!take) {
      // Mostly unknown: sample its area on a coarse lattice.
      int unknown = 0, total = 0;
      for (double y = rb.min_y + 0.25; y < rb.max_y; y += 0.5) {
        for (double x = rb.min_x + 0.25; x < rb.max_x; x += 0.5) {
          ++total;
          unknown += map.state(map.cell_of({x, y})) == CellState::kUnknown;
        }
      }
      take = total > 0 && unknown > options_.region_unknown_share * total;
    }
    if (!take) continue;
    ids.push_back(r);
    ord.centres.push_back({0.5 * (rb.min_x + rb.max_x), 0.5 * (rb.min_y + rb.max_y)});
    ord.indices.push_back({static_cast<double>(cx), static_cast<double>(cy)});
  }
  std::vector<int> order = tdle_order(ord, options_.exact_below);
  previous_order_.clear();
  debug_.order.clear();
  for (int k : order) {
    previous_order_.push_back(ord.indices[k]);
    debug_.order.push_back(ids[k]);
    debug_.region_states[ids[k]] = RegionState::kRemaining;
  }
  // The first region in the order that holds points, and the next one's centre.
  size_t first = 0;
  while (first < order.size() && count[ids[order[first]]] == 0) ++first;
  *region = first < order.size() ? ids[order[first]] : grid.region_of(points_.front());
  *toward = first + 1 < order.size() ? ord.centres[order[first + 1]] : robot;
  if (first < order.size()) debug_.region_states[*region] = RegionState::kVisiting;

}

PlannerDecision TdlePlanner::select_target(const PlannerInput& in, const RegionGrid& grid, int region, Vec2 toward) {
  const OccupancyGrid& map = *in.map;
  const Vec2 robot = in.pose.position();
  std::vector<Vec2> cand;
  for (const Vec2& p : points_) {
    if (grid.region_of(p) == region) cand.push_back(p);
  }
  if (cand.empty()) cand = points_;
  std::vector<double> G, IG, M;
  for (const Vec2& p : cand) {
    G.push_back(-distance(p, toward));
    int n = 0;
    for (const Vec2& q : points_) {
      n += std::fabs(q.x - p.x) <= options_.ig_radius_m && std::fabs(q.y - p.y) <= options_.ig_radius_m;
    }
    IG.push_back(n);
    double bearing = std::fabs(wrap_angle(std::atan2(p.y - robot.y, p.x - robot.x) - in.pose.yaw));
    M.push_back(std::exp(2.0 * (2.0 * bearing / M_PI - 1.0)));
  }
  auto z = [](std::vector<double> v) {
    double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size(), var = 0.0;
    for (double x : v) var += (x - mean) * (x - mean);
    double sd = std::sqrt(var / v.size());
    for (double& x : v) x = sd > 1e-12 ? (x - mean) / sd : 0.0;
    return v;
  };
  std::vector<double> zg = z(G), zi = z(IG);
  size_t best = 0;
  double best_score = -1e18;
  for (size_t k = 0; k < cand.size(); ++k) {
    double s = 0.5 * zg[k] + 0.5 * zi[k] - M[k];
    if (s > best_score) {
      best_score = s;
      best = k;
    }
  }
  last_goal_s_ = in.time_s;
  debug_.has_target = true;
  debug_.target = cand[best];
  // Re-choosing the goal it already pursues changes nothing: navigation
  // keeps its path, its replanning and its unreachable verdict.
  if (goal_.holds(cand[best]) && in.navigating) return PlannerDecision::keep();
  // A point only the sweep found may lie behind an opening narrower than
  // the robot: navigation may look at it from a view point.
  if (!swept(cand[best])) return goal_.go(cand[best], in.time_s);
  sweep_known_before_ = known_cell_count(map);
  return goal_.look_at(cand[best], in.time_s);
}

PlannerDecision TdlePlanner::plan(const PlannerInput& in) {
  check_input(in, "tdle", /*needs_costmap=*/true, /*needs_scan=*/false);
  const OccupancyGrid& map = *in.map;
  const Vec2 robot = in.pose.position();
  if (!started_) {
    started_ = true;
    global_tree_.reset(robot);
    local_tree_.reset(robot);
    last_time_ = last_found_s_ = in.time_s;
  }
  phantom_.update(map, robot);
  // The sweep's frontier cells, kept every cycle: the update is
  // incremental (this cycle's changes), so a cycle without it would leave
  // the cells that changed then out of the next sweep (maze w55: the sweep
  // found nothing beyond a corridor mapped while it waited, and TDLE
  // declared done at 63.8 %).
  update_frontier_cells(in, options_.sweep_cells, &frontier_generation_, &frontier_cells_);
  if (!known_.update(in)) return PlannerDecision::keep();
  const double res = map.resolution();
  const CellIndex lo = known_.lo(), hi = known_.hi();
  const Box2 box{lo.x * res, lo.y * res, (hi.x + 1) * res, (hi.y + 1) * res};
  // Sampling: both trees grow; their frontier points are filtered.
  grow_trees(map, box, robot, in.time_s);
  take_events(in);
  if (streak_.exhausted(in.time_s, options_.give_up_after_s)) return PlannerDecision::done();
  filter_points(in);
  drop_unreachable(in);
  // The trees' idle clock: the last cycle a point of theirs was left (a
  // swept point does not restart it, so the sweeps follow one another).
  if (std::any_of(points_.begin(), points_.end(), [&](Vec2 p) { return !swept(p); })) last_found_s_ = in.time_s;
  sweep_if_idle(in);
  debug_.frontiers = points_;
  if (points_.empty()) {
    // Done once the trees have found nothing that survives the filter for
    // idle_done_s.
    debug_.has_target = false;
    goal_.drop();
    if (in.time_s - last_found_s_ >= options_.idle_done_s) return PlannerDecision::done();
    return PlannerDecision::keep();
  }
  // The pursued goal is re-sent, not re-chosen, while it is still a
  // frontier point; a new target is chosen when it is reached, found
  // unreachable or dropped by the filter (checked every resend period).
  const RegionGrid grid = region_grid(box);
  if (goal_.active() && in.navigating) {
    bool alive = std::any_of(points_.begin(), points_.end(), [&](Vec2 p) { return goal_.holds(p); });
    if (!alive && dropped_region_ < 0) {
      dropped_region_ = grid.region_of(goal_.goal());
      wait_until_s_ = region_has_frontier(map, grid.box_of(dropped_region_)) ? in.time_s + options_.regrow_wait_s : -1.0;
    }
    if (alive || in.time_s - last_goal_s_ < options_.resend_period_s) return PlannerDecision::keep();
  }
  // The dropped goal's region waits for its points, before the regions are
  // ordered (the order is scored against the previous one, which a wait
  // must not change).
  if (dropped_region_ >= 0 && in.time_s < wait_until_s_ &&
      std::count_if(points_.begin(), points_.end(), [&](Vec2 p) { return grid.region_of(p) == dropped_region_; }) <
          options_.region_min_points) {
    return PlannerDecision::keep();
  }
  dropped_region_ = -1;

  // Segmentation: regions over the known box, ordered; then the target.
  int region = 0;
  Vec2 toward;
  order_regions(map, grid, robot, &region, &toward);
  return select_target(in, grid, region, toward);
}

}  // namespace hphs
