#include "planner/oracle/oracle_planner.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>

#include "planner/common/coverage.h"
#include "planner/navigation/costmap.h"
#include "planner/common/tour.h"

namespace hphs {

Vec2 OraclePlanner::raster_center(int i) const {
  const double res = truth_.resolution();
  return {(truth_.lo().x + i % truth_.width() + 0.5) * res, (truth_.lo().y + i / truth_.width() + 0.5) * res};
}

int OraclePlanner::coarse_of(Vec2 p) const {
  const double res = truth_.resolution();
  int x = std::clamp(static_cast<int>(std::floor(p.x / res)) - truth_.lo().x, 0, truth_.width() - 1);
  int y = std::clamp(static_cast<int>(std::floor(p.y / res)) - truth_.lo().y, 0, truth_.height() - 1);
  return (y / factor_) * cw_ + x / factor_;
}

// Path distances (m) on the coarse grid from one cell (8-connected; no
// diagonal step between two blocked cells); INFINITY where unreached.
std::vector<float> OraclePlanner::dijkstra(int s) {
  std::vector<float> d(pass_.size(), INFINITY);
  const float step = static_cast<float>(factor_ * truth_.resolution());
  search_.run(
      cw_, ch_, s, 0.0f,
      [&](int i, int j, int k) {
        if (!pass_[j]) return -1.0f;
        if (k >= 4 && !pass_[i + kNeighbourDx[k]] && !pass_[i + kNeighbourDy[k] * cw_]) return -1.0f;
        return step * kNeighbourStep[k];
      },
      [](int, int) { return 0.0f; },
      [&](int i, float g) {
        d[i] = g;
        return true;
      });
  return d;
}

const std::vector<float>& OraclePlanner::field(int c) {
  if (field_[c].empty()) field_[c] = dijkstra(coarse_of(raster_center(cand_[c])));
  return field_[c];
}

void OraclePlanner::prepare() {
  const GroundTruth& t = truth_;
  const int w = t.width(), h = t.height();
  const double res = t.resolution();
  SightRaster sight;
  sight.width = w;
  sight.height = h;
  sight.blocked.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) sight.blocked[y * w + x] = t.occupied({t.lo().x + x, t.lo().y + y});
  }
  // Clear cells: where the robot fits (the ground truth's configuration
  // space) and navigation's costmap, drawn on the true raster, is not
  // lethal: the same integer test as planner/costmap.cc.
  const double lr = options_.lethal_radius_m / res;
  const int lethal2 = static_cast<int>(std::floor(lr * lr));
  const int r = static_cast<int>(std::ceil(lr));
  std::vector<uint8_t> clear(sight.blocked.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!t.reachable({t.lo().x + x, t.lo().y + y})) continue;
      bool ok = true;
      for (int dy = -r; dy <= r && ok; ++dy) {
        for (int dx = -r; dx <= r && ok; ++dx) {
          if (dx * dx + dy * dy > lethal2) continue;
          const int xx = x + dx, yy = y + dy;
          ok = xx >= 0 && yy >= 0 && xx < w && yy < h && !sight.blocked[yy * w + xx];
        }
      }
      clear[y * w + x] = ok;
    }
  }
  factor_ = std::max(1, static_cast<int>(std::lround(options_.path_cell_m / res)));
  cw_ = (w + factor_ - 1) / factor_;
  ch_ = (h + factor_ - 1) / factor_;
  pass_.assign(static_cast<size_t>(cw_) * ch_, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) pass_[(y / factor_) * cw_ + x / factor_] |= clear[y * w + x];
  }

  // Candidates: per block of viewpoint_spacing_m, the clear cell nearest the
  // block's centre, so that a corridor narrower than the lattice still gets
  // one; and per block of 0.3 m, the cell of the clear region's boundary
  // nearest its centre: the poses closest to gaps and corners, from which
  // the ground truth's sweep sees into shadow pockets (sim/truth/ground_truth.h).
  const double range_cells = std::min(options_.sensor_range_m, options_.free_range_m) / res;
  std::vector<int> seen;
  std::vector<uint8_t> mark(static_cast<size_t>(w) * h, 0);  // CellRuns' scratch
  std::vector<uint32_t> stamp;
  uint32_t stamp_id = 0;
  auto boundary = [&](int x, int y) {
    return x == 0 || y == 0 || x == w - 1 || y == h - 1 || !clear[y * w + x - 1] || !clear[y * w + x + 1] ||
           !clear[(y - 1) * w + x] || !clear[(y + 1) * w + x];
  };
  auto add_lattice = [&](int step, bool on_boundary) {
    for (int by = 0; by < h; by += step) {
      for (int bx = 0; bx < w; bx += step) {
        int best = -1;
        double best_d = INFINITY;
        for (int y = by; y < std::min(by + step, h); ++y) {
          for (int x = bx; x < std::min(bx + step, w); ++x) {
            if (!clear[y * w + x] || (on_boundary && !boundary(x, y))) continue;
            const double d = std::hypot(x - (bx + 0.5 * step), y - (by + 0.5 * step));
            if (d < best_d) {
              best_d = d;
              best = y * w + x;
            }
          }
        }
        if (best < 0) continue;
        visible_cells(sight, best % w, best / w, range_cells, options_.rays, &seen, &stamp, &stamp_id);
        std::vector<int> here;
        for (int i : seen) {
          if (t.in_region({t.lo().x + i % w, t.lo().y + i / w})) here.push_back(i);
        }
        cand_.push_back(best);
        sees_.emplace_back(here, w, &mark);
      }
    }
  };
  add_lattice(std::max(1, static_cast<int>(std::lround(options_.viewpoint_spacing_m / res))), false);
  add_lattice(std::max(1, static_cast<int>(std::lround(0.3 / res))), true);
  field_.assign(cand_.size(), {});
  fails_.assign(cand_.size(), 0);
  prepared_ = true;
}

OraclePlanner::CellRuns::CellRuns(const std::vector<int>& cells, int width, std::vector<uint8_t>* mark) {
  if (cells.empty()) return;
  // The cells are marked on a raster-sized scratch and read back row by row
  // over their bounding box (a view's cells come in the rays' order; sorting
  // them was a fifth of an oracle run). The scratch is left clear.
  std::vector<uint8_t>& m = *mark;
  int x0 = cells[0] % width, x1 = x0, y0 = cells[0] / width, y1 = y0;
  for (int i : cells) {
    const int x = i % width, y = i / width;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
    m[static_cast<size_t>(i)] = 1;
  }
  std::vector<uint32_t> runs;
  for (int y = y0; y <= y1; ++y) {
    const size_t row = static_cast<size_t>(y) * width;
    for (int x = x0; x <= x1; ++x) {
      if (!m[row + x]) continue;
      const int start = x;
      for (; x <= x1 && m[row + x]; ++x) m[row + x] = 0;
      runs.push_back(static_cast<uint32_t>(row + start));
      runs.push_back(static_cast<uint32_t>(x - start));
    }
  }
  runs_.assign(runs.begin(), runs.end());
}

bool OraclePlanner::unknown(const OccupancyGrid& map, int i) const {
  CellIndex g{truth_.lo().x + i % truth_.width(), truth_.lo().y + i / truth_.width()};
  return !map.contains(g) || map.state_at(map.index(g)) == CellState::kUnknown;
}

bool OraclePlanner::nothing_left(const OccupancyGrid& map, int c) const {
  size_t n = 0;
  sees_[c].for_each([&](int i) { n += unknown(map, i); });
  // The same bar as the cover's: a viewpoint the cover would not choose now
  // is skipped, one it would choose is not (else the tour empties and is
  // re-planned every cycle).
  return static_cast<int>(n) < min_gain_now_;
}

void OraclePlanner::replan(Vec2 robot, const OccupancyGrid& map) {
  ++replans_;
  order_.clear();
  tour_.clear();
  // The cover of what is still unknown: lazy greedy (a set's gain only
  // shrinks, so a popped set whose fresh gain still tops the heap is the
  // greedy pick; ties go to the lowest index, as in greedy_cover).
  // open: 0 not yet looked at, 1 known, 2 unknown (coverable), 3 covered.
  // A candidate's set is its cells at 2; a cell's state only goes from 2 to
  // 3, so each set is read off the candidate's own cells when needed.
  std::vector<uint8_t> open(static_cast<size_t>(truth_.width()) * truth_.height(), 0);
  std::vector<int> gain(cand_.size(), 0);
  int n_coverable = 0;
  for (size_t c = 0; c < cand_.size(); ++c) {
    if (fails_[c] >= options_.max_unreachable) continue;
    sees_[c].for_each([&](int i) {
      if (open[i] == 0) {
        open[i] = unknown(map, i) ? 2 : 1;
        n_coverable += open[i] == 2;
      }
      gain[c] += open[i] == 2;
    });
  }
  const int target = static_cast<int>(std::ceil(options_.cover_fraction * n_coverable));
  const int min_gain = std::max(1, options_.min_gain_cells);
  min_gain_now_ = min_gain;
  using Item = std::pair<int, int>;  // (gain, -candidate)
  std::priority_queue<Item> q;
  for (size_t c = 0; c < gain.size(); ++c) {
    if (gain[c] >= min_gain) q.push({gain[c], -static_cast<int>(c)});
  }
  std::vector<int> chosen;
  int covered = 0;
  while (covered < target && !q.empty()) {
    auto [g, nc] = q.top();
    q.pop();
    const int c = -nc;
    int fresh = 0;
    sees_[c].for_each([&](int i) { fresh += open[i] == 2; });
    if (fresh < g) {
      if (fresh >= min_gain) q.push({fresh, nc});
      continue;
    }
    chosen.push_back(c);
    sees_[c].for_each([&](int i) {
      if (open[i] == 2) {
        open[i] = 3;
        ++covered;
      }
    });
  }
  if (chosen.empty()) return;

  // The tour: node 0 is the robot.
  const std::vector<float> from_robot = dijkstra(coarse_of(robot));
  std::vector<int> nodes;
  for (int c : chosen) {
    if (std::isfinite(from_robot[coarse_of(raster_center(cand_[c]))])) nodes.push_back(c);
  }
  const int n = static_cast<int>(nodes.size()) + 1;
  DistanceMatrix d(n, std::vector<double>(n, 0.0));
  for (int a = 0; a < n; ++a) {
    const std::vector<float>& f = a == 0 ? from_robot : field(nodes[a - 1]);
    for (int b = 1; b < n; ++b) {
      if (a != b) d[a][b] = f[coarse_of(raster_center(cand_[nodes[b - 1]]))];
    }
    if (a > 0) d[a][0] = from_robot[coarse_of(raster_center(cand_[nodes[a - 1]]))];
  }
  std::vector<int> order = plan_tour(d);
  if (tour_length_m_ < 0) tour_length_m_ = tour_length(order, d);
  for (size_t k = 1; k < order.size(); ++k) {
    order_.push_back(nodes[order[k] - 1]);
    tour_.push_back(raster_center(cand_[order_.back()]));
  }
}

// The viewpoint itself when navigation can plan to it; otherwise the
// farthest point of the true shortest path to it that lies inside the map's
// window and off the costmap's lethal cells.
Vec2 OraclePlanner::goal_toward(int c, const PlannerInput& in) {
  const Vec2 vp = raster_center(cand_[c]);
  const OccupancyGrid& map = *in.map;
  const Costmap& cm = *in.costmap;
  if (map.contains(map.cell_of(vp)) && !cm.lethal(map.cell_of(vp))) return vp;
  const std::vector<float>& f = field(c);
  int i = coarse_of(in.pose.position());
  Vec2 best = vp;
  const double cell = factor_ * truth_.resolution();
  const CellIndex lo = truth_.lo();
  for (int guard = 0; guard < cw_ * ch_ && std::isfinite(f[i]) && f[i] > 0.0f; ++guard) {
    const int x = i % cw_, y = i / cw_;
    int next = i;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= cw_ || yy >= ch_) continue;
        if (f[yy * cw_ + xx] < f[next]) next = yy * cw_ + xx;
      }
    }
    if (next == i) break;
    i = next;
    const Vec2 p{lo.x * truth_.resolution() + (i % cw_ + 0.5) * cell, lo.y * truth_.resolution() + (i / cw_ + 0.5) * cell};
    const CellIndex pc = map.cell_of(p);
    if (!map.contains(pc)) break;
    if (!cm.lethal(pc)) best = p;
  }
  return best;
}

void OraclePlanner::pop_front() {
  order_.erase(order_.begin());
  tour_.erase(tour_.begin());
  goal_.drop();
}

PlannerDecision OraclePlanner::plan(const PlannerInput& in) {
  check_input(in, "oracle", /*needs_costmap=*/true, /*needs_scan=*/false);
  if (!prepared_) prepare();
  const OccupancyGrid& map = *in.map;
  for (const NavEvent& e : in.events) {
    if (looking_ && goal_.about(e)) {
      goal_.drop();
      looking_ = false;
      continue;
    }
    if (!goal_.about(e) || order_.empty()) continue;
    goal_.drop();
    const int c = order_.front();
    const bool at_viewpoint = same_point(goal_.goal(), raster_center(cand_[c]));
    if (e.kind == NavEvent::Kind::kUnreachable) {
      ++fails_[c];
      need_plan_ = true;
    } else if (at_viewpoint) {
      // Visited: what it still has not mapped from here it will not map
      // from here later either (cells between the LiDAR's columns, or seen
      // only from its exact centre), so it is never chosen again.
      fails_[c] = std::max(fails_[c], options_.max_unreachable);
      pop_front();
    }
  }
  // Done once the map knows finish_completion of the observable region
  // (counted from the map's changes: a recount every cycle was a fifteenth
  // of an oracle run).
  if (in.changes == nullptr || map.generation() != known_generation_) {
    known_.recount(map);
    known_generation_ = map.generation();
  } else {
    known_.apply(*in.changes);
  }
  const double completion =
      truth_.region().empty() ? 0.0 : static_cast<double>(known_.region_cells()) / truth_.region().size();
  if (completion >= options_.finish_completion) {
    debug_.has_target = false;
    return PlannerDecision::done();
  }
  // A viewpoint whose cells the map already knows (seen on the way) is skipped.
  while (!order_.empty() && nothing_left(map, order_.front())) pop_front();
  if (order_.empty() && !need_plan_ && replans_ > 0 && idle_cycles_ == 0) need_plan_ = true;
  if (need_plan_) {
    replan(in.pose.position(), map);
    need_plan_ = false;
    goal_.drop();
  }
  debug_.frontiers = tour_;
  if (order_.empty()) {
    debug_.has_target = false;
    if (completion >= options_.finish_completion) return PlannerDecision::done();
    // Not there yet, and no viewpoint adds min_gain_cells: retry with any
    // gain now and then, a few times (what is left is then mostly cells
    // between the LiDAR's columns: chasing them one by one drove hundreds
    // of metres on the hazards worlds); never claim done.
    if (++idle_cycles_ % 20 == 1 && low_gain_replans_ < kMaxLowGainReplans) {
      ++low_gain_replans_;
      const int keep = options_.min_gain_cells;
      options_.min_gain_cells = 1;
      replan(in.pose.position(), map);
      options_.min_gain_cells = keep;
    }
    if (order_.empty()) return low_gain_replans_ < kMaxLowGainReplans ? PlannerDecision::keep() : close_look(in);
  }
  looking_ = false;
  Vec2 g = goal_toward(order_.front(), in);
  // An intermediate goal where the robot already stands gets it no closer:
  // the viewpoint counts as unreachable from here.
  for (int guard = 0; guard < 4 && !order_.empty(); ++guard) {
    const int c = order_.front();
    if (same_point(g, raster_center(cand_[c])) || distance(g, in.pose.position()) > 0.6) break;
    ++fails_[c];
    pop_front();
    if (order_.empty()) return PlannerDecision::keep();  // re-planned next cycle
    g = goal_toward(order_.front(), in);
  }
  debug_.has_target = true;
  debug_.target = g;
  if (goal_.active() && in.navigating && distance(g, goal_.goal()) < 1.0) return PlannerDecision::keep();
  PlannerDecision d = goal_.go(g, in.time_s);
  // The viewpoint itself is taken as a pose; an intermediate goal on the
  // way to it is a place to pass.
  if (same_point(g, raster_center(cand_[order_.front()]))) d.tolerance_m = options_.viewpoint_tolerance_m;
  return d;
}

PlannerDecision OraclePlanner::close_look(const PlannerInput& in) {
  if (looking_ && goal_.active() && in.navigating) return PlannerDecision::keep();
  looking_ = false;
  if (static_cast<int>(looked_.size()) >= options_.max_close_looks) return PlannerDecision::keep();
  const OccupancyGrid& map = *in.map;
  const Vec2 robot = in.pose.position();
  const CellIndex lo = truth_.lo();
  const int w = truth_.width(), h = truth_.height();
  // Where most of what is left lies: per free map cell beside an unknown
  // observable one, the unknown observable cells within 1 m (an integral
  // image over the raster); the largest count first, the nearest of equal
  // counts. A sliver along a wall loses to the unseen half of a room.
  std::vector<uint8_t> open(static_cast<size_t>(w) * h);
  std::vector<int> sum(static_cast<size_t>(w + 1) * (h + 1), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      open[i] = truth_.in_region({lo.x + x, lo.y + y}) && unknown(map, i);
      sum[(y + 1) * (w + 1) + x + 1] = open[i] + sum[y * (w + 1) + x + 1] + sum[(y + 1) * (w + 1) + x] - sum[y * (w + 1) + x];
    }
  }
  const int r = static_cast<int>(std::lround(1.0 / truth_.resolution()));
  auto open_near = [&](int x, int y) {
    const int x0 = std::max(0, x - r), y0 = std::max(0, y - r), x1 = std::min(w, x + r + 1), y1 = std::min(h, y + r + 1);
    return sum[y1 * (w + 1) + x1] - sum[y0 * (w + 1) + x1] - sum[y1 * (w + 1) + x0] + sum[y0 * (w + 1) + x0];
  };
  std::optional<Vec2> best;
  int best_n = 0;
  double best_d = INFINITY;
  for (int i = 0; i < w * h; ++i) {
    if (!open[i]) continue;
    const CellIndex c{lo.x + i % w, lo.y + i / w};
    const int count = open_near(i % w, i / w);
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                              CellIndex{c.x, c.y - 1}}) {
      if (!map.contains(n) || map.state_at(map.index(n)) != CellState::kFree) continue;
      const Vec2 p = map.center_of(n);
      const double d = distance(p, robot);
      if (count < best_n || (count == best_n && d >= best_d) ||
          std::any_of(looked_.begin(), looked_.end(), [&](Vec2 q) { return distance(p, q) < 0.6; })) {
        continue;
      }
      best_n = count;
      best_d = d;
      best = p;
    }
  }
  if (!best) return PlannerDecision::keep();  // nothing left to try: the run ends stuck, never complete
  looked_.push_back(*best);
  looking_ = true;
  debug_.has_target = true;
  debug_.target = *best;
  return goal_.look_at(*best, in.time_s);
}

}  // namespace hphs
