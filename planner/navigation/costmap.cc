#include "planner/navigation/costmap.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hphs {

// row[xx] = min(row[xx], dy2 + (xx - x)^2) for xx in [xa, xb]: an obstacle
// at column x, dy2 away in squared rows, lowers a row's distances. The
// squares come from a table and the minimum has no branch, so the loop
// vectorises (it was most of recompute()).
void Costmap::lower_row(uint16_t* row, int xa, int xb, int x, int dy2) {
  const int s = soft_cells_;
  if (static_cast<int>(squares_.size()) != 2 * s + 1) {
    squares_.resize(2 * s + 1);
    for (int k = -s; k <= s; ++k) squares_[k + s] = static_cast<uint16_t>(k * k);
  }
  const uint16_t* sq = &squares_[xa - x + s];  // xa - x >= -s, xb - x <= s
  for (int xx = xa; xx <= xb; ++xx) row[xx] = static_cast<uint16_t>(std::min<int>(row[xx], dy2 + sq[xx - xa]));
}

// Returns true when the whole costmap had to be (and was) recomputed.
bool Costmap::prepare(const OccupancyGrid& map) {
  const double res = map.resolution();
  lethal2_ = static_cast<int>(std::floor(std::pow(options_.lethal_radius_m / res, 2)));
  soft_cells_ = static_cast<int>(std::ceil(options_.soft_radius_m / res));
  body2_ = static_cast<int>(std::floor(std::pow(options_.body_radius_m / res, 2)));
  if (map_ == &map && generation_ == map.generation()) return false;
  map_ = &map;
  generation_ = map.generation();
  dist2_.assign(static_cast<size_t>(map.width()) * map.height(), 0);
  extra_.assign(dist2_.size(), 0.0f);
  recompute({map.origin_x(), map.origin_y()}, {map.origin_x() + map.width() - 1, map.origin_y() + map.height() - 1});
  return true;
}

void Costmap::update(const OccupancyGrid& map, CellIndex dirty_lo, CellIndex dirty_hi) {
  if (!prepare(map)) recompute(dirty_lo, dirty_hi);
}

void Costmap::update(const OccupancyGrid& map, const std::vector<CellChange>& changes) {
  if (prepare(map)) return;
  const int w = map.width(), h = map.height(), s = soft_cells_;
  for (const CellChange& c : changes) {
    const int x = c.cell.x - map.origin_x(), y = c.cell.y - map.origin_y();
    if (c.before == CellState::kOccupied) {
      recompute(c.cell, c.cell);  // an obstacle vanished: its disc must be rebuilt
    } else if (c.after == CellState::kOccupied) {
      int xa = std::max(0, x - s), xb = std::min(w - 1, x + s), ya = std::max(0, y - s), yb = std::min(h - 1, y + s);
      for (int yy = ya; yy <= yb; ++yy) lower_row(&dist2_[yy * w], xa, xb, x, (yy - y) * (yy - y));
      refresh_extra(xa, ya, xb, yb);
    } else {
      refresh_extra(x, y, x, y);  // unknown <-> free: its own step cost only
    }
  }
}

void Costmap::recompute(CellIndex glo, CellIndex ghi) {
  const OccupancyGrid& map = *map_;
  const int w = map.width(), h = map.height();
  const int s = soft_cells_;
  const uint16_t cap = static_cast<uint16_t>(s * s + 1);
  // Local box of the cells to recompute, and the box of their sources.
  int x0 = std::max(0, glo.x - map.origin_x() - s), y0 = std::max(0, glo.y - map.origin_y() - s);
  int x1 = std::min(w - 1, ghi.x - map.origin_x() + s);
  int y1 = std::min(h - 1, ghi.y - map.origin_y() + s);
  if (x0 > x1 || y0 > y1) return;
  for (int y = y0; y <= y1; ++y) std::fill(&dist2_[y * w + x0], &dist2_[y * w + x1] + 1, cap);
  int sx0 = std::max(0, x0 - s), sy0 = std::max(0, y0 - s);
  int sx1 = std::min(w - 1, x1 + s), sy1 = std::min(h - 1, y1 + s);
  std::vector<uint8_t>& st = row_states_;
  st.resize(static_cast<size_t>(sx1 - sx0 + 1));
  for (int y = sy0; y <= sy1; ++y) {
    map.classify_span(y * w + sx0, sx1 - sx0 + 1, st.data());
    for (int x = sx0; x <= sx1; ++x) {
      if (st[x - sx0] != static_cast<uint8_t>(CellState::kOccupied)) continue;
      int ya = std::max(y0, y - s), yb = std::min(y1, y + s);
      int xa = std::max(x0, x - s), xb = std::min(x1, x + s);
      for (int yy = ya; yy <= yb; ++yy) lower_row(&dist2_[yy * w], xa, xb, x, (yy - y) * (yy - y));
    }
  }
  refresh_extra(x0, y0, x1, y1);
}

void Costmap::refresh_extra(int x0, int y0, int x1, int y1) {
  const OccupancyGrid& map = *map_;
  const int w = map.width(), s = soft_cells_;
  // The soft cost by squared distance, once per geometry: linear in the
  // distance from soft_radius_m inwards, and on through the lethal zone
  // (the nearer an obstacle, the dearer the step).
  if (soft_by_d2_.size() != static_cast<size_t>(s * s) || soft_key_ != std::make_pair(lethal2_, options_.soft_cost)) {
    const double lethal = std::sqrt(static_cast<double>(lethal2_));
    const double span = std::max(1e-6, s - lethal);
    soft_by_d2_.resize(static_cast<size_t>(s * s));
    for (int d2 = 0; d2 < s * s; ++d2) {
      const double d = std::sqrt(static_cast<double>(d2));
      soft_by_d2_[d2] = static_cast<float>(options_.soft_cost * (1.0 - (d - lethal) / span));
    }
    soft_key_ = {lethal2_, options_.soft_cost};
  }
  const float unknown = static_cast<float>(options_.unknown_cost);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      int i = y * w + x;
      float e = map.state_at(i) == CellState::kUnknown ? unknown : 0.0f;
      int d2 = dist2_[i];
      if (d2 < s * s) e += soft_by_d2_[d2];
      extra_[i] = e;
    }
  }
}

}  // namespace hphs
