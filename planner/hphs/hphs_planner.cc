#include "planner/hphs/hphs_planner.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <unordered_set>
#include <utility>

#include "planner/common/frontier_cells.h"

namespace hphs {

namespace {

struct WindowCount {
  int unknown = 0, occupied = 0, total = 0;
};

WindowCount count_window(const OccupancyGrid& map, Vec2 p, double half_m) {
  WindowCount w;
  CellIndex c = map.cell_of(p);
  int r = static_cast<int>(std::lround(half_m / map.resolution()));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      CellState s = map.state({c.x + dx, c.y + dy});
      w.unknown += s == CellState::kUnknown;
      w.occupied += s == CellState::kOccupied;
      ++w.total;
    }
  }
  return w;
}

}  // namespace

bool HphsPlanner::valid_on_map(const OccupancyGrid& map, Vec2 p) const {
  WindowCount w = count_window(map, p, options_.window_half_m);
  double unknown = static_cast<double>(w.unknown) / w.total;
  double occupied = static_cast<double>(w.occupied) / w.total;
  if (unknown <= options_.min_unknown_fraction || unknown >= options_.max_unknown_fraction) return false;
  if (occupied >= options_.max_occupied_fraction) return false;
  return count_window(map, p, options_.obstacle_clearance_m).occupied == 0;
}

namespace {

// Whether the unknown cells 4-connected to cell `seed` (unknown) number at
// least `need`, or reach the map window's edge (unknown beyond it).
bool opens_into_unknown(const OccupancyGrid& map, int seed, int need) {
  std::unordered_set<int> seen{seed};
  std::vector<int> todo{seed};
  while (!todo.empty() && static_cast<int>(seen.size()) < need) {
    const CellIndex c = map.cell_at(todo.back());
    todo.pop_back();
    const CellIndex next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const CellIndex& q : next) {
      if (!map.contains(q)) return true;
      const int i = map.index(q);
      if (map.state_at(i) == CellState::kUnknown && seen.insert(i).second) todo.push_back(i);
    }
  }
  return static_cast<int>(seen.size()) >= need;
}

// The state of cell w, unknown outside the map's window.
CellState state_or_unknown(const OccupancyGrid& map, CellIndex w) {
  return map.contains(w) ? map.state(w) : CellState::kUnknown;
}

// Steps from p along (ax, ay), at most `limit` steps, to the first cell whose
// state `stops` accepts: the step count (0 when none within the limit) and
// that cell's state.
template <class Stops>
std::pair<int, CellState> walk_until(const OccupancyGrid& map, CellIndex p, int ax, int ay, int limit, Stops stops) {
  for (int k = 1; k <= limit; ++k) {
    const CellState st = state_or_unknown(map, {p.x + k * ax, p.y + k * ay});
    if (stops(st)) return {k, st};
  }
  return {0, CellState::kUnknown};
}

// How free cell p is walled in along (ax, ay), walking both ways through
// free cells, each walk ending within span_max in all: 2 when both end at a
// mapped wall, 1 when one does and the other at unknown cells (a wall seen
// at a grazing angle maps as free cells with unknown ones beyond), else 0.
int walled_across(const OccupancyGrid& map, CellIndex p, int ax, int ay, double span_max) {
  const int reach = static_cast<int>(span_max / (map.resolution() * std::hypot(ax, ay)));
  const auto not_free = [](CellState st) { return st != CellState::kFree; };
  int ends = 0, walls = 0, width = 0;
  for (int sign : {1, -1}) {
    const auto [k, st] = walk_until(map, p, sign * ax, sign * ay, reach - width, not_free);
    if (k == 0) continue;
    ++ends;
    walls += st == CellState::kOccupied;
    width += k;
  }
  return ends == 2 ? walls : 0;
}

// Whether the frontier cell c, seen from the free cell q near it, closes a
// passage: along the way q -> c, the `depth` cells past c are unknown, and
// q and the `depth` cells behind it are free and walled in (walled_across,
// square to that way), half of them at least by two mapped walls (one wall
// and unknown cells is also the edge of a room whose far side is unseen);
// and walls mapped across c itself leave the robot's centre room to pass.
// A corridor's mapped end is; a hole
// in a wall, whose ends are the only walls in sight, is not, nor is the
// tip of a narrowing corner.
bool closes_passage(const OccupancyGrid& map, CellIndex q, CellIndex c, double span_max, int depth, double lethal_m) {
  const int dx = (c.x > q.x) - (c.x < q.x), dy = (c.y > q.y) - (c.y < q.y);
  for (int k = 1; k <= depth; ++k) {
    const CellIndex a{c.x + k * dx, c.y + k * dy};
    if (!map.contains(a)) break;
    if (map.state(a) != CellState::kUnknown) return false;
  }
  // The mouth itself, across c: mapped walls on both sides closer than
  // the robot's centre can pass between (a corner narrowing to its tip,
  // not a corridor) rule it out.
  {
    const double step = map.resolution() * std::hypot(dx, dy);
    const int reach = static_cast<int>(span_max / step);
    const auto occupied = [](CellState st) { return st == CellState::kOccupied; };
    const int left = walk_until(map, c, -dy, dx, reach, occupied).first;
    const int right = walk_until(map, c, dy, -dx, reach, occupied).first;
    if (left > 0 && right > 0 && (left + right) * step <= 2.0 * lethal_m) return false;
  }
  int both = 0;
  for (int k = 0; k <= depth; ++k) {
    const CellIndex b{q.x - k * dx, q.y - k * dy};
    const int walls = map.contains(b) && map.state(b) == CellState::kFree ? walled_across(map, b, -dy, dx, span_max) : 0;
    if (walls == 0) return false;
    both += walls == 2;
  }
  return 2 * both >= depth + 1;
}

}  // namespace

bool HphsPlanner::near_visited(Vec2 p) const {
  return std::any_of(visited_.begin(), visited_.end(),
                     [&](const Vec2& v) { return distance(v, p) < options_.revisit_radius_m; });
}

bool HphsPlanner::settled(const OccupancyGrid& map, Vec2 p) const {
  WindowCount w = count_window(map, p, options_.recheck_half_m);
  return w.occupied >= options_.recheck_max_occupied || w.unknown <= options_.recheck_min_unknown;
}

bool HphsPlanner::line_of_sight(const OccupancyGrid& map, Vec2 a, Vec2 b) const {
  // Frontier points lie on the known/unknown edge: their own cells (and
  // the cells next to them) may be unknown; the sight line between them
  // must cross free space only (fov_sensor_model), or not hit an obstacle.
  const CellIndex ca = map.cell_of(a), cb = map.cell_of(b);
  auto near_end = [&](CellIndex c) {
    return (std::abs(c.x - ca.x) <= 1 && std::abs(c.y - ca.y) <= 1) ||
           (std::abs(c.x - cb.x) <= 1 && std::abs(c.y - cb.y) <= 1);
  };
  bool clear = true;
  walk_line(ca, cb, [&](CellIndex c) {
    const CellState st = map.state(c);
    clear = st != CellState::kOccupied &&
            (!options_.fov_sensor_model || st == CellState::kFree || near_end(c));
    return clear;
  });
  return clear;
}

void HphsPlanner::add_samples(const std::vector<FrontierPoint>& samples, const OccupancyGrid& map,
                              Vec2 robot, bool global) {
  for (const FrontierPoint& s : samples) {
    const int kind = static_cast<int>(s.kind);
    // A point at the robot's feet is being seen to already; taken as a
    // goal it would be visited at once and sampled again next cycle.
    bool skip = distance(s.p, robot) < options_.min_sample_distance_m;
    skip = skip || unreachable_.near(s.p, options_.unreachable_radius_m);
    if (global) skip = skip || near_visited(s.p);
    // A point the per-cycle recheck would drop at once is not added either:
    // it would only shadow a better one through the duplicate tests.
    if (skip || !valid_on_map(map, s.p) || settled(map, s.p)) continue;
    if (phantom_.phantom_point(map, s.p, options_.window_half_m)) continue;
    // Published code: against its own kind's memory, and every current one.
    // The termination search looks afresh, without the memory.
    for (const Vec2& m : global ? std::vector<Vec2>{} : memory_[kind]) {
      if (distance(m, s.p) < options_.dedup_radius_m[kind]) {
        skip = true;
        break;
      }
    }
    if (skip) continue;
    for (const Frontier& f : frontiers_) {
      double d = distance(f.p, s.p);
      // Paper: dropped if a frontier already lies within its field of view.
      if (d < options_.dedup_any_m ||
          (d < options_.fov_radius_m && d >= options_.fov_min_range_m && line_of_sight(map, s.p, f.p))) {
        skip = true;
        break;
      }
    }
    if (skip) continue;
    frontiers_.push_back({s.p, s.kind, global, false, now_s_});
    memory_[kind].push_back(s.p);
  }
}

void HphsPlanner::prune(const OccupancyGrid& map, const Pose2& pose) {
  const Vec2 robot = pose.position();
  auto gone = [&](const Frontier& f) {
    bool is_goal = goal_.holds(f.p);
    double visited = is_goal ? options_.visited_goal_radius_m : options_.visited_radius_m;
    if (!f.global && distance(f.p, robot) < visited) {
      visited_.push_back(f.p);  // the termination searches do not send the robot back
      return true;
    }
    if (phantom_.phantom_point(map, f.p, options_.window_half_m)) return true;
    if (f.dense) return count_window(map, f.p, options_.recheck_half_m).unknown <= options_.recheck_min_unknown;
    if (!settled(map, f.p)) return false;
    // A termination search's goal that settled with the robot already near
    // it (within twice the goal's visited radius) was seen to from there: a
    // later search that finds it open again (a wall's cells that steep rays
    // mark and grazing rays from afar clear) does not send the robot back.
    // One that settled while the robot was still far off is not marked: the
    // mark would hide what lies around it (soak worlds that ended at 58 to
    // 89 % with the rule for any settled goal).
    if (f.global && is_goal && distance(f.p, robot) < 2.0 * options_.visited_goal_radius_m) visited_.push_back(f.p);
    return true;
  };
  frontiers_.erase(std::remove_if(frontiers_.begin(), frontiers_.end(), gone), frontiers_.end());
}

std::vector<double> HphsPlanner::gains(const std::vector<Vec2>& cand, const OccupancyGrid& map,
                                       const Pose2& pose, const std::vector<double>& travel) const {
  const size_t n = cand.size();
  std::vector<double> gd(n), go(n), gi(n);
  const int half = static_cast<int>(std::lround(0.5 * options_.kernel_m / map.resolution()));
  for (size_t j = 0; j < n; ++j) {
    Vec2 d = cand[j] - pose.position();
    gd[j] = travel.empty() ? norm(d) : travel[j];  // Eq. 5: travelling distance
    double theta = std::fabs(wrap_angle(std::atan2(d.y, d.x) - pose.yaw));
    go[j] = std::exp(2.0 * (2.0 * theta / kPi - 1.0));  // Eq. 6
    // Eq. 7: mean cell score over the k x k kernel, exponentiated.
    CellIndex c = map.cell_of(cand[j]);
    double sum = 0.0;
    int cells = 0;
    for (int dy = -half; dy <= half; ++dy) {
      for (int dx = -half; dx <= half; ++dx) {
        CellState s = map.state({c.x + dx, c.y + dy});
        sum += s == CellState::kUnknown ? options_.s_unknown
                                        : (s == CellState::kFree ? options_.s_free : options_.s_occupied);
        ++cells;
      }
    }
    gi[j] = std::exp(sum / cells);
  }
  auto normalise = [](std::vector<double>& v) {
    auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    double a = *lo, span = *hi - *lo;
    for (double& x : v) x = span > 1e-12 ? (x - a) / span : 0.0;
  };
  normalise(gd);
  normalise(go);
  normalise(gi);
  std::vector<double> gain(n);
  for (size_t j = 0; j < n; ++j) {
    gain[j] = options_.tau3 * gi[j] - options_.tau1 * gd[j] - options_.tau2 * go[j];  // Eq. 8
  }
  return gain;
}

int HphsPlanner::select(const std::vector<Vec2>& cand, const OccupancyGrid& map, const Pose2& pose) const {
  if (cand.empty()) return -1;
  std::vector<double> g = gains(cand, map, pose);
  return static_cast<int>(std::max_element(g.begin(), g.end()) - g.begin());  // Eq. 9
}

std::vector<double> HphsPlanner::path_distances(const PlannerInput& in) {
  // The expansion is the costly half; between expansions the robot moves
  // at most max speed x period, so the ranking barely changes.
  if (in.time_s - field_time_s_ >= options_.path_period_s - 1e-9 || field_generation_ != in.map->generation()) {
    field_.expand(in.pose.position());
    field_time_s_ = in.time_s;
    field_generation_ = in.map->generation();
  }
  std::vector<double> out(frontiers_.size());
  for (size_t j = 0; j < frontiers_.size(); ++j) out[j] = field_.distance_to(frontiers_[j].p);
  return out;
}

void HphsPlanner::add_dense_frontier(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  const int w = map.width();
  const std::vector<uint8_t>& flags = dense_flags_;  // up to date (plan())
  // A flagged cell is unknown with free neighbours: within a cell of the
  // known cells' box. The grouping and the counts run in that box's own
  // raster (n x m), row by row in the window's order.
  int x0, y0, x1, y1;
  if (!known_.local_box(map, 1, 0, &x0, &y0, &x1, &y1)) return;  // nothing known: no group at all
  const int n = x1 - x0 + 1, m = y1 - y0 + 1;
  const auto global = [&](int b) { return (y0 + b / n) * w + x0 + b % n; };
  std::vector<uint8_t> boxed(static_cast<size_t>(n) * m);
  for (int y = y0; y <= y1; ++y) std::copy_n(&flags[static_cast<size_t>(y) * w + x0], n, &boxed[(y - y0) * n]);
  std::vector<int> group_of, sizes;
  group_frontier_cells(boxed, n, m, options_.dense_group_radius_cells, &group_of, &sizes);
  // A cell counts when its group is large enough, or when it is an open
  // edge cell (dense_check_open_edges) whose group of them is.
  // 1: counts; kPassage: counts, and closes a passage (exempt from the
  // revisit rule below).
  constexpr uint8_t kPassage = 2;
  std::vector<uint8_t> counts(boxed.size(), 0);
  for_each_flagged(boxed, 0, n * m, [&](int b) { counts[b] = sizes[group_of[b]] >= options_.dense_check_min_cells; });
  const int passage = options_.dense_passage_min_cells;
  if (passage > 0 && in.costmap != nullptr) {
    // A group of at least `passage` cells, however far under the group
    // minimum, counts when it lies in a passage and opens into unknown space
    // of some size:
    // - a free cell within the lethal radius of it (and 2 cells) lies outside
    //   the lethal zone (the robot's centre may stand there), and has mapped
    //   walls on its two sides square to the way to the group, at most
    //   2 lethal + 0.4 m apart (a corridor made for the robot), and so do the
    //   2 lethal / cell cells behind it (closes_passage);
    // - the 2 lethal / cell cells past the group, that way, are unknown;
    // - its unknown cells join at least a disc of radius E / 2 of unknown
    //   (or the map's edge): a place worth a look. A solid obstacle's unseen
    //   inside, behind the holes of its outline, is smaller (a pillar's
    //   beside a wall on indoor 2 held about 50 cells).
    const double lethal = in.costmap->options().lethal_radius_m;
    const double span_max = 2.0 * lethal + 0.4;
    const int depth = static_cast<int>(2.0 * lethal / map.resolution());
    const int near = std::max(2, static_cast<int>(std::ceil(lethal / map.resolution() - 1e-9)));
    const double half_range_cells = 0.5 * options_.lidar.max_range_m / map.resolution();
    const int pocket = static_cast<int>(std::ceil(kPi * half_range_cells * half_range_cells));
    std::vector<uint8_t> in_passage(sizes.size(), 0);
    for_each_flagged(boxed, 0, n * m, [&](int b) {
      const int g = group_of[b];
      if (in_passage[g] || sizes[g] < passage) return;
      const CellIndex c = map.cell_at(global(b));
      bool walled = false;
      for (int dy = -near; dy <= near && !walled; ++dy) {
        for (int dx = -near; dx <= near && !walled; ++dx) {
          const CellIndex q{c.x + dx, c.y + dy};
          walled = (dx != 0 || dy != 0) && map.contains(q) && map.state(q) == CellState::kFree &&
                   !in.costmap->lethal_at(map.index(q)) && closes_passage(map, q, c, span_max, depth, lethal);
        }
      }
      in_passage[g] = walled && opens_into_unknown(map, global(b), pocket);
    });
    // Exempt from the revisit rule: the robot may have come within the
    // visited radius of a corridor's mouth without a view down it
    // (TurtleBot2, generated hazards world 69: done at 67 %).
    for_each_flagged(boxed, 0, n * m, [&](int b) {
      if (in_passage[group_of[b]]) counts[b] = kPassage;
    });
  }
  if (options_.dense_check_open_edges) {
    std::vector<uint8_t> open;
    mark_open_edge_groups(map, flags, options_.dense_group_radius_cells, options_.dense_check_min_cells, &open,
                          &known_);
    for (int y = y0; y <= y1; ++y) {
      for_each_flagged(open, y * w + x0, y * w + x1 + 1, [&](int i) { counts[(y - y0) * n + (i - y * w - x0)] = 1; });
    }
  }
  if (in.costmap != nullptr) {
    field_.expand(in.pose.position());
    field_time_s_ = in.time_s;
    field_generation_ = map.generation();
  }
  // The nearest cell by path distance; when the coarse field reaches none
  // (a narrow door closes at 0.3 m cells), the nearest one in a straight
  // line, and navigation's finer search decides (an unreachable one is
  // blacklisted and the next check takes another).
  double best = std::numeric_limits<double>::infinity(), best_line = best;
  Vec2 pick, pick_line;
  for_each_flagged(counts, 0, n * m, [&](int b) {
    const int i = global(b);
    if (phantom_.phantom_at(i)) return;
    Vec2 p = map.center_of(map.cell_at(i));
    bool dead = counts[b] != kPassage && near_visited(p);
    dead = dead || unreachable_.near(p, options_.unreachable_radius_m);
    if (dead) return;
    double line = distance(p, in.pose.position());
    if (line < best_line) {
      best_line = line;
      pick_line = p;
    }
    double d = in.costmap != nullptr ? field_.distance_to(p) : line;
    if (d >= 0.0 && d < best) {
      best = d;
      pick = p;
    }
  });
  if (!std::isfinite(best_line)) return;  // no group at all
  frontiers_.push_back(
      {std::isfinite(best) ? pick : pick_line, FrontierKind::kImage, /*global=*/true, /*dense=*/true, now_s_});
}

void HphsPlanner::take_events(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  for (const NavEvent& e : in.events) {
    if (!goal_.about(e)) continue;
    streak_.record(e, in.time_s);
    const Vec2 goal = goal_.goal();
    if (looking_) {
      looks_.looked(e.kind == NavEvent::Kind::kReached, known_cell_count(map) - known_before_look_);
      looking_ = false;
      goal_.drop();
      continue;
    }
    // Reached and still a frontier (the robot stood there and it did not
    // clear), or unreachable: deleted, and the place remembered.
    const bool still_there = std::any_of(frontiers_.begin(), frontiers_.end(),
                                         [&](const Frontier& f) { return same_point(f.p, goal); });
    if (e.kind == NavEvent::Kind::kUnreachable || still_there) {
      unreachable_.add(goal);
      // A termination search's find that failed: its neighbourhood is what
      // the searches would offer next (the cells of one sliver or pocket),
      // so it is given up as a visited place is.
      if (options_.revisit_failed_searches && goal_from_search_) visited_.push_back(goal);
      if (e.kind == NavEvent::Kind::kUnreachable) looks_.add(goal);
      frontiers_.erase(std::remove_if(frontiers_.begin(), frontiers_.end(),
                                      [&](const Frontier& f) {
                                        return distance(f.p, goal) < options_.unreachable_radius_m;
                                      }),
                       frontiers_.end());
    }
    goal_.drop();
  }
}

void HphsPlanner::sample(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  const Pose2& pose = in.pose;
  // Hybrid sampling, filter.
  if (options_.lidar_sampling) add_samples(sample_lidar_frontiers(*in.scan, options_.lidar), map, pose.position());
  if (options_.image_sampling) {
    const CellBox known{known_.lo(), known_.hi()};
    add_samples(sample_image_frontiers(map, pose.position(), options_.image.window_half_m, options_.image,
                                       known_.valid() ? &known : nullptr),
                map, pose.position());
  }
  prune(map, pose);
}

std::optional<PlannerDecision> HphsPlanner::terminate(const PlannerInput& in) {
  const OccupancyGrid& map = *in.map;
  const Pose2& pose = in.pose;
  // Algorithm 1's termination, as the published code: one global search
  // (and our dense check). The first scans leave a speckled edge (cells
  // waiting for their second hit) and can leave no frontier at all, so
  // the verdict must hold for done_confirm_cycles cycles in a row; the
  // costly searches run on the first and the last of them.
  ++idle_cycles_;
  if (idle_cycles_ == 1 || idle_cycles_ >= options_.done_confirm_cycles) {
    const CellBox known{known_.lo(), known_.hi()};
    add_samples(sample_image_frontiers(map, pose.position(), options_.image.global_window_half_m, options_.image,
                                       known_.valid() ? &known : nullptr),
                map, pose.position(), /*global=*/true);
    prune(map, pose);
    if (frontiers_.empty() && options_.dense_check_min_cells > 0) add_dense_frontier(in);
  }
  if (frontiers_.empty() && looking_ && in.navigating) return PlannerDecision::keep();
  if (frontiers_.empty() && options_.look_at_unreachable && idle_cycles_ >= options_.done_confirm_cycles) {
    // Only at the verdict: what a look would show is often seen later
    // on the way, and a look mid-run is a detour.
    Vec2 p;
    looking_ = false;
    if (looks_.next(map, pose.position(), &p, in.costmap)) {
      looking_ = true;
      known_before_look_ = known_cell_count(map);
      idle_cycles_ = 0;
      return goal_.look_at(p, in.time_s);
    }
  }
  if (frontiers_.empty()) {
    // Keep the last subregion grid for the result map, all filtered out.
    debug_.frontiers.clear();
    debug_.frontier_kinds.clear();
    debug_.has_target = false;
    debug_.order.clear();
    for (RegionState& st : debug_.region_states) st = RegionState::kFiltered;
    if (idle_cycles_ >= options_.done_confirm_cycles) return PlannerDecision::done();
    return PlannerDecision::keep();
  }
  return std::nullopt;  // the searches found a frontier: on with it
}

void HphsPlanner::segment_known(const PlannerInput& in, std::vector<int>* region_of_out) {
  const OccupancyGrid& map = *in.map;
  // Subregions over the known map's bounding box; the grid grows with it.
  // Known bounds, kept incrementally from the map's changes (plan()).
  const CellIndex lo = known_.lo(), hi = known_.hi();
  const double res = map.resolution();
  Box2 bounds{lo.x * res, lo.y * res, (hi.x + 1) * res, (hi.y + 1) * res};
  if (n_w_ == 0) n_w_ = n_h_ = options_.arrangement.initial_cells;
  if (options_.subregions) {
    if ((bounds.max_x - bounds.min_x) / n_w_ > options_.arrangement.max_cell_size_m) ++n_w_;
    if ((bounds.max_y - bounds.min_y) / n_h_ > options_.arrangement.max_cell_size_m) ++n_h_;
    subregions_ = segment(bounds, n_w_, n_h_);
  } else {
    subregions_ = segment(bounds, 1, 1);
  }
  const int nw = options_.subregions ? n_w_ : 1, nh = options_.subregions ? n_h_ : 1;
  std::vector<int>& region_of = *region_of_out;
  region_of.assign(frontiers_.size(), 0);
  for (size_t i = 0; i < frontiers_.size(); ++i) {
    const Vec2 p = frontiers_[i].p;
    int cx = std::clamp(static_cast<int>((p.x - bounds.min_x) / (bounds.max_x - bounds.min_x) * nw), 0, nw - 1);
    int cy = std::clamp(static_cast<int>((p.y - bounds.min_y) / (bounds.max_y - bounds.min_y) * nh), 0, nh - 1);
    region_of[i] = cy * nw + cx;
    ++subregions_[region_of[i]].frontiers;
  }
}

std::vector<double> HphsPlanner::reachable_travel(const PlannerInput& in, std::vector<int>* region_of_io) {
  // Path distances; frontiers no path reaches sit this cycle out (unless
  // none is reachable: then Euclidean for all, and navigation decides).
  std::vector<double> travel;
  std::vector<int>& region_of = *region_of_io;
  none_reachable_ = false;
  if (options_.path_distances && in.costmap != nullptr) {
    travel = path_distances(in);
    bool any = std::any_of(travel.begin(), travel.end(), [](double d) { return d >= 0.0; });
    none_reachable_ = !any;
    if (any) {
      for (size_t i = 0; i < frontiers_.size(); ++i) {
        if (travel[i] < 0.0) {
          --subregions_[region_of[i]].frontiers;
          region_of[i] = -1;
        }
      }
      if (options_.drop_unreachable) {
        // Paper, Sec. III-B: unreachable frontiers are deleted in real time.
        // Dense-check points stay: the coarse field closes narrow doors,
        // and navigation's finer search decides those.
        size_t k = 0;
        for (size_t i = 0; i < frontiers_.size(); ++i) {
          if (region_of[i] < 0 && !frontiers_[i].dense && frontiers_[i].added_s < field_time_s_) continue;
          frontiers_[k] = frontiers_[i];
          region_of[k] = region_of[i];
          travel[k] = travel[i];
          ++k;
        }
        frontiers_.resize(k);
        region_of.resize(k);
        travel.resize(k);
      }
    } else {
      travel.clear();
    }
  }
  return travel;
}

std::vector<int> HphsPlanner::arrange_subregions(const Pose2& pose, const std::vector<int>& region_of,
                                                 const std::vector<double>& travel, std::vector<int>* active_out) {
  std::vector<int>& active = *active_out;
  active.clear();
  std::vector<Vec2> centres;
  std::vector<double> first_leg;
  for (size_t r = 0; r < subregions_.size(); ++r) {
    if (subregions_[r].frontiers > 0) {
      active.push_back(static_cast<int>(r));
      centres.push_back(subregions_[r].center);
      if (!travel.empty()) {
        double best = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < frontiers_.size(); ++i) {
          if (region_of[i] == static_cast<int>(r)) best = std::min(best, travel[i]);
        }
        first_leg.push_back(best);
      }
    }
  }
  std::vector<int> order = arrange(centres, pose.position(), previous_order_, options_.arrangement, first_leg);
  previous_order_.clear();
  for (int k : order) previous_order_.push_back(centres[k]);
  selected_ = active[order[0]];
  return order;
}

PlannerDecision HphsPlanner::select(const PlannerInput& in, const std::vector<int>& region_of,
                                    const std::vector<double>& travel, const std::vector<int>& order,
                                    const std::vector<int>& active) {
  const OccupancyGrid& map = *in.map;
  const Pose2& pose = in.pose;
  std::vector<Vec2> cand;
  std::vector<double> cand_travel;
  std::vector<bool> cand_global;
  for (size_t i = 0; i < frontiers_.size(); ++i) {
    if (region_of[i] != selected_) continue;
    cand.push_back(frontiers_[i].p);
    cand_global.push_back(frontiers_[i].global);
    if (!travel.empty()) cand_travel.push_back(travel[i]);
  }
  std::vector<double> gain = gains(cand, map, pose, cand_travel);
  size_t best = static_cast<size_t>(std::max_element(gain.begin(), gain.end()) - gain.begin());
  if (goal_.active() && in.navigating) {
    for (size_t j = 0; j < cand.size(); ++j) {
      if (goal_.holds(cand[j]) && gain[best] - gain[j] < options_.switch_margin) best = j;
    }
  }
  Vec2 target = cand[best];

  debug_ = {};
  // FrontierKind's values, then the two termination searches' finds.
  enum class Label : int { kGap, kOpenSector, kImage, kGlobalSearch, kDenseCheck };
  static_assert(static_cast<int>(Label::kImage) == static_cast<int>(FrontierKind::kImage));
  debug_.kind_names = {"gap", "open sector", "image", "global search", "dense check"};
  for (const Frontier& f : frontiers_) {
    const Label label = f.dense ? Label::kDenseCheck : (f.global ? Label::kGlobalSearch : static_cast<Label>(f.kind));
    debug_.frontiers.push_back(f.p);
    debug_.frontier_kinds.push_back(static_cast<int>(label));
  }
  debug_.has_target = true;
  debug_.target = target;
  for (size_t r = 0; r < subregions_.size(); ++r) {
    debug_.regions.push_back(subregions_[r].box);
    debug_.region_states.push_back(static_cast<int>(r) == selected_
                                       ? RegionState::kVisiting
                                       : (subregions_[r].frontiers > 0 ? RegionState::kRemaining : RegionState::kFiltered));
  }
  for (int k : order) debug_.order.push_back(active[k]);
  if (goal_.holds(target) && in.navigating) return PlannerDecision::keep();
  // The goal held still stands: it is a frontier some subregion holds.
  const auto goal_stands = [&] {
    if (!goal_.active() || !in.navigating) return false;
    for (size_t i = 0; i < frontiers_.size(); ++i) {
      if (goal_.holds(frontiers_[i].p) && region_of[i] >= 0) return true;
    }
    return false;
  };
  const auto keep_goal = [&] {
    debug_.target = goal_.goal();
    return PlannerDecision::keep();
  };
  // Commitment: a goal that still stands is kept for min_commit_s, so the
  // target cannot flip between subregions faster than the robot can act.
  if (in.time_s - goal_.since_s() < options_.min_commit_s && goal_stands()) return keep_goal();
  // Oscillation: the robot went A, B, A and would now go to B again. Two
  // targets whose order flips with the robot's position (it stands on the
  // boundary of two subregions and each step toward one makes the other
  // first) hold it in place: a TurtleBot3 Burger switched 536 times between
  // two points 6 m apart on generated rooms world 143 and ended `stuck`.
  // The current goal is kept until it is reached, removed or unreachable,
  // or the choice moves to a third target.
  if (goal_.active() && switches_.repeats(goal_.goal(), target) && goal_stands()) return keep_goal();
  switches_.record(target);
  // When all that is left is the dense check's find and no path reaches
  // it, it is looked at from a view point (behind a slit), and each look
  // leaves the next dense check another cell of what is still unknown;
  // earlier, an unreachable frontier is dropped, as the paper does.
  const bool only_dense = std::all_of(frontiers_.begin(), frontiers_.end(), [](const Frontier& f) { return f.dense; });
  goal_from_search_ = cand_global[best];
  return none_reachable_ && only_dense ? goal_.look_at(target, in.time_s) : goal_.go(target, in.time_s);
}

PlannerDecision HphsPlanner::plan(const PlannerInput& in) {
  check_input(in, "hphs", /*needs_costmap=*/false, /*needs_scan=*/options_.lidar_sampling);
  const OccupancyGrid& map = *in.map;
  const Pose2& pose = in.pose;
  take_events(in);
  // Kept from the map's changes, so every cycle, whatever it decides.
  known_.update(in);
  if (in.costmap != nullptr) field_.update(*in.costmap, options_.path_cell_factor, in.changes);
  if (options_.dense_check_min_cells > 0) {
    // Every cycle, so that no change is missed; the predicate's thresholds
    // are the defaults (the group radius only matters to the grouping).
    update_frontier_cells(in, FrontierCellOptions{}, &dense_generation_, &dense_flags_);
  }
  if (streak_.exhausted(in.time_s, options_.give_up_after_s)) return PlannerDecision::done();
  now_s_ = in.time_s;
  phantom_.update(map, pose.position());
  if (map.state(map.cell_of(pose.position())) != CellState::kFree) return PlannerDecision::keep();

  // Algorithm 1: hybrid sampling and the filter; termination when no
  // frontier is left; segmentation into subregions; their arrangement
  // (Eq. 3, 4); the frontier selection inside the first one (Eq. 5-8).
  sample(in);
  if (frontiers_.empty()) {
    if (std::optional<PlannerDecision> verdict = terminate(in)) return *verdict;
  }
  idle_cycles_ = 0;
  looking_ = false;
  std::vector<int> region_of;
  segment_known(in, &region_of);
  const std::vector<double> travel = reachable_travel(in, &region_of);
  std::vector<int> active;
  const std::vector<int> order = arrange_subregions(pose, region_of, travel, &active);
  return select(in, region_of, travel, order, active);
}

}  // namespace hphs
