#include "planner/oracle_planner.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "planner/common/coverage.h"
#include "planner/common/tour.h"

namespace hphs {

namespace {

// Path distances on a coarse grid of clear cells (8-connected Dijkstra).
class CoarseGrid {
 public:
  CoarseGrid(const GroundTruth& t, const std::vector<uint8_t>& clear, int factor)
      : t_(t), f_(factor), w_((t.width() + factor - 1) / factor), h_((t.height() + factor - 1) / factor) {
    pass_.assign(static_cast<size_t>(w_) * h_, 0);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        // Passable if any of its fine cells is clear, so that a door just
        // wide enough for the robot stays open at the coarse scale.
        for (int fy = y * f_; fy < std::min((y + 1) * f_, t.height()); ++fy) {
          for (int fx = x * f_; fx < std::min((x + 1) * f_, t.width()); ++fx) {
            pass_[y * w_ + x] |= clear[static_cast<size_t>(fy) * t.width() + fx];
          }
        }
      }
    }
  }
  int cell_of(int fx, int fy) const { return (fy / f_) * w_ + fx / f_; }
  // Distances (m) from coarse cell s to every cell; infinity where unreachable.
  std::vector<double> from(int s) const {
    std::vector<double> d(pass_.size(), INFINITY);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    d[s] = 0.0;
    q.push({0.0, s});
    const double step = f_ * t_.resolution();
    while (!q.empty()) {
      auto [g, i] = q.top();
      q.pop();
      if (g > d[i]) continue;
      int x = i % w_, y = i / w_;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w_ || yy >= h_) continue;
          int j = yy * w_ + xx;
          if (!pass_[j]) continue;
          double ng = g + step * (dx && dy ? M_SQRT2 : 1.0);
          if (ng < d[j]) {
            d[j] = ng;
            q.push({ng, j});
          }
        }
      }
    }
    return d;
  }

 private:
  const GroundTruth& t_;
  int f_, w_, h_;
  std::vector<uint8_t> pass_;
};

}  // namespace

void OraclePlanner::make_tour(Vec2 start) {
  const GroundTruth& t = truth_;
  const int w = t.width(), h = t.height();
  const double res = t.resolution();
  auto fine_of = [&](Vec2 p) {
    return CellIndex{static_cast<int>(std::floor(p.x / res)) - t.lo().x,
                     static_cast<int>(std::floor(p.y / res)) - t.lo().y};
  };
  auto center = [&](int x, int y) { return Vec2{(t.lo().x + x + 0.5) * res, (t.lo().y + y + 0.5) * res}; };

  SightRaster sight;
  sight.width = w;
  sight.height = h;
  sight.blocked.resize(static_cast<size_t>(w) * h);
  std::vector<uint8_t> region(sight.blocked.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      CellIndex g{t.lo().x + x, t.lo().y + y};
      sight.blocked[y * w + x] = t.occupied(g);
      region[y * w + x] = t.in_region(g);
    }
  }
  // Clear cells: free region cells with no true obstacle within the clearance.
  const int r = static_cast<int>(std::ceil(options_.clearance_m / res));
  std::vector<uint8_t> clear(sight.blocked.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!region[y * w + x] || sight.blocked[y * w + x]) continue;
      bool ok = true;
      for (int dy = -r; dy <= r && ok; ++dy) {
        for (int dx = -r; dx <= r && ok; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          int xx = x + dx, yy = y + dy;
          ok = xx >= 0 && yy >= 0 && xx < w && yy < h && !sight.blocked[yy * w + xx];
        }
      }
      clear[y * w + x] = ok;
    }
  }
  CoarseGrid grid(t, clear, std::max(1, static_cast<int>(std::lround(options_.path_cell_m / res))));
  CellIndex s = fine_of(start);
  std::vector<double> from_start = grid.from(grid.cell_of(s.x, s.y));

  // Coverage elements: region cells on a sub-lattice.
  std::vector<int> element_of(sight.blocked.size(), -1);
  int n_elements = 0;
  const int stride = std::max(1, options_.target_stride_cells);
  for (int y = 0; y < h; y += stride) {
    for (int x = 0; x < w; x += stride) {
      if (region[y * w + x]) element_of[y * w + x] = n_elements++;
    }
  }
  // Candidate viewpoints and what each sees.
  std::vector<CellIndex> cands;
  std::vector<std::vector<int>> sets, cells;
  std::vector<int> seen;
  std::vector<uint32_t> stamp;
  uint32_t stamp_id = 0;
  const int step = std::max(1, static_cast<int>(std::lround(options_.viewpoint_spacing_m / res)));
  for (int y = step / 2; y < h; y += step) {
    for (int x = step / 2; x < w; x += step) {
      if (!clear[y * w + x] || !std::isfinite(from_start[grid.cell_of(x, y)])) continue;
      visible_cells(sight, x, y, options_.sensor_range_m / res, options_.rays, &seen, &stamp, &stamp_id);
      std::vector<int> elems, here;
      const double free_r2 = std::pow(options_.free_range_m / res, 2);
      for (int i : seen) {
        const int ex = i % w - x, ey = i / w - y;
        if (!sight.blocked[i] && ex * ex + ey * ey > free_r2) continue;
        if (element_of[i] < 0) continue;
        elems.push_back(element_of[i]);
        here.push_back(i);
      }
      cands.push_back({x, y});
      sets.push_back(std::move(elems));
      cells.push_back(std::move(here));
    }
  }
  std::vector<int> chosen = greedy_cover(sets, n_elements, 1, options_.cover_fraction);

  // The tour: node 0 is the start.
  std::vector<std::vector<double>> dist_from;
  dist_from.push_back(from_start);
  for (int c : chosen) dist_from.push_back(grid.from(grid.cell_of(cands[c].x, cands[c].y)));
  const int n = static_cast<int>(chosen.size()) + 1;
  DistanceMatrix d(n, std::vector<double>(n, 0.0));
  auto node_cell = [&](int k) { return k == 0 ? grid.cell_of(s.x, s.y) : grid.cell_of(cands[chosen[k - 1]].x, cands[chosen[k - 1]].y); };
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) d[a][b] = a == b ? 0.0 : dist_from[a][node_cell(b)];
  }
  std::vector<int> order = plan_tour(d);
  tour_length_m_ = tour_length(order, d);
  for (size_t k = 1; k < order.size(); ++k) {
    int c = chosen[order[k] - 1];
    tour_.push_back(center(cands[c].x, cands[c].y));
    tour_targets_.push_back(cells[c]);
  }
}

bool OraclePlanner::nothing_left(const OccupancyGrid& map, size_t k) const {
  const std::vector<int>& cells = tour_targets_[k];
  size_t unknown = 0;
  for (int i : cells) {
    CellIndex g{truth_.lo().x + i % truth_.width(), truth_.lo().y + i / truth_.width()};
    unknown += !map.contains(g) || map.state(g) == CellState::kUnknown;
  }
  return unknown <= options_.skip_unknown_fraction * cells.size();
}

PlannerDecision OraclePlanner::plan(const PlannerInput& in) {
  if (!planned_) {
    make_tour(in.pose.position());
    planned_ = true;
  }
  for (const NavEvent& e : in.events) {
    if (next_ < tour_.size() && distance(e.goal, tour_[next_]) < 1e-9) {
      ++next_;  // reached, or unreachable after all: on to the next
      sent_ = false;
    }
  }
  while (next_ < tour_.size() && nothing_left(*in.map, next_)) {
    ++next_;
    sent_ = false;
  }
  debug_.frontiers.assign(tour_.begin() + static_cast<long>(std::min(next_, tour_.size())), tour_.end());
  if (next_ >= tour_.size()) {
    debug_.has_target = false;
    return PlannerDecision::done();
  }
  debug_.has_target = true;
  debug_.target = tour_[next_];
  if (sent_ && in.navigating) return PlannerDecision::keep();
  sent_ = true;
  return PlannerDecision::go(tour_[next_]);
}

}  // namespace hphs
