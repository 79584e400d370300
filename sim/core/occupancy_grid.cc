#include "sim/core/occupancy_grid.h"

#include <algorithm>

namespace hphs {

OccupancyGrid::OccupancyGrid(double resolution_m, double free_prob, double occupied_prob)
    : resolution_(resolution_m),
      free_lo_(prob_to_log_odds(free_prob)),
      occupied_lo_(prob_to_log_odds(occupied_prob)) {}

void OccupancyGrid::ensure_contains(CellIndex lo, CellIndex hi, int pad) {
  if (width_ > 0 && contains(lo) && contains(hi)) return;
  int x0 = origin_x_, y0 = origin_y_, x1 = origin_x_ + width_, y1 = origin_y_ + height_;
  if (width_ == 0) {
    x0 = lo.x - pad;
    y0 = lo.y - pad;
    x1 = hi.x + 1 + pad;
    y1 = hi.y + 1 + pad;
  } else {
    if (lo.x < x0) x0 = lo.x - pad;
    if (lo.y < y0) y0 = lo.y - pad;
    if (hi.x >= x1) x1 = hi.x + 1 + pad;
    if (hi.y >= y1) y1 = hi.y + 1 + pad;
  }
  int nw = x1 - x0, nh = y1 - y0;
  std::vector<float> next(static_cast<size_t>(nw) * nh, 0.0f);
  for (int y = 0; y < height_; ++y) {
    const float* src = &data_[static_cast<size_t>(y) * width_];
    float* dst = &next[static_cast<size_t>(y + origin_y_ - y0) * nw + (origin_x_ - x0)];
    std::copy(src, src + width_, dst);
  }
  data_.swap(next);
  origin_x_ = x0;
  origin_y_ = y0;
  width_ = nw;
  height_ = nh;
  ++generation_;
}

bool OccupancyGrid::known_bounds(CellIndex* lo, CellIndex* hi) const {
  int x0 = width_, y0 = height_, x1 = -1, y1 = -1;
  for (int y = 0; y < height_; ++y) {
    const float* row = &data_[static_cast<size_t>(y) * width_];
    for (int x = 0; x < width_; ++x) {
      if (classify(row[x]) != CellState::kUnknown) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < 0) return false;
  *lo = {origin_x_ + x0, origin_y_ + y0};
  *hi = {origin_x_ + x1, origin_y_ + y1};
  return true;
}

}  // namespace hphs
