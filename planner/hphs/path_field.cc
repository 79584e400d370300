#include "planner/hphs/path_field.h"

#include <algorithm>
#include <cmath>

namespace hphs {

namespace {
// floor division, so negative global cells map to the right coarse cell
int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
}  // namespace

void PathField::rebuild(const Costmap& cm, int cx0, int cy0, int cx1, int cy1) {
  const OccupancyGrid& map = cm.map();
  cx0 = std::max(cx0, 0);
  cy0 = std::max(cy0, 0);
  cx1 = std::min(cx1, w_ - 1);
  cy1 = std::min(cy1, h_ - 1);
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      uint8_t pass = 0;
      for (int dy = 0; dy < factor_ && !pass; ++dy) {
        for (int dx = 0; dx < factor_ && !pass; ++dx) {
          CellIndex c{(ox_ + cx) * factor_ + dx, (oy_ + cy) * factor_ + dy};
          if (!map.contains(c)) continue;
          int i = map.index(c);
          pass = map.state_at(i) == CellState::kFree && cm.traversable_at(i);
        }
      }
      uint8_t& cell = passable_[static_cast<size_t>(cy) * w_ + cx];
      if (cell != pass) changed_ = true;
      cell = pass;
    }
  }
}

void PathField::update(const Costmap& cm, int factor, const std::vector<CellChange>* changes) {
  const OccupancyGrid& map = cm.map();
  if (changes == nullptr || &map != map_ || map.generation() != generation_ || factor != factor_) {
    map_ = &map;
    generation_ = map.generation();
    factor_ = factor;
    cell_m_ = map.resolution() * factor;
    ox_ = floor_div(map.origin_x(), factor);
    oy_ = floor_div(map.origin_y(), factor);
    w_ = floor_div(map.origin_x() + map.width() - 1, factor) - ox_ + 1;
    h_ = floor_div(map.origin_y() + map.height() - 1, factor) - oy_ + 1;
    passable_.assign(static_cast<size_t>(w_) * h_, 0);
    rebuild(cm, 0, 0, w_ - 1, h_ - 1);
    changed_ = true;
  } else {
    // A changed cell moves the inflation around it up to the lethal radius.
    // The coarse cells that covers are marked first, so that each is
    // rebuilt once however many changes lie near it.
    const int reach = static_cast<int>(std::ceil(cm.options().lethal_radius_m / map.resolution())) + 1;
    dirty_.resize(passable_.size(), 0);
    dirty_list_.clear();
    for (const CellChange& c : *changes) {
      const int cx0 = std::max(floor_div(c.cell.x - reach, factor) - ox_, 0);
      const int cy0 = std::max(floor_div(c.cell.y - reach, factor) - oy_, 0);
      const int cx1 = std::min(floor_div(c.cell.x + reach, factor) - ox_, w_ - 1);
      const int cy1 = std::min(floor_div(c.cell.y + reach, factor) - oy_, h_ - 1);
      for (int cy = cy0; cy <= cy1; ++cy) {
        for (int cx = cx0; cx <= cx1; ++cx) {
          const int i = cy * w_ + cx;
          if (dirty_[i]) continue;
          dirty_[i] = 1;
          dirty_list_.push_back(i);
        }
      }
    }
    for (const int i : dirty_list_) {
      rebuild(cm, i % w_, i / w_, i % w_, i / w_);
      dirty_[i] = 0;
    }
  }
}

void PathField::expand(Vec2 from) {
  int sx, sy;
  const int s = coarse_index(from, &sx, &sy);
  // The distances are a function of the source cell and the passable
  // cells alone: with neither changed they are those of the last
  // expansion. (In HPHS's end game the termination's dense check expands
  // every cycle, while the robot stays in one coarse cell for several.)
  if (!changed_ && s == source_) return;
  changed_ = false;
  source_ = s;
  const size_t n = passable_.size();
  dist_.assign(n, -1.0f);
  if (s < 0) return;
  // Dijkstra with a bucket queue (Dial's): buckets half a cell wide, so a
  // step (at least a cell) always lands in a later bucket, and every label
  // in the bucket being emptied is final, whatever order it is emptied in.
  // The distances are the search's unique fixed point (planner/navigation/
  // best_first.h), those of a heap-ordered Dijkstra, at O(1) a push and pop
  // instead of O(log n): this search was a tenth of an HPHS run. The robot's
  // own cell is the source even inside the inflation; the grid itself stays
  // the costmap's.
  const float cell = static_cast<float>(cell_m_);
  float step[8];
  for (int k = 0; k < 8; ++k) step[k] = kNeighbourStep[k] * cell;
  const float buckets_per_m = 2.0f / cell;
  const int off[8] = {1, -1, w_, -w_, w_ + 1, -w_ + 1, w_ - 1, -w_ - 1};
  label_.assign(n, INFINITY);
  for (std::vector<int>& bucket : buckets_) bucket.clear();
  auto push = [&](int j, float g) {
    const size_t b = static_cast<size_t>(g * buckets_per_m);
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    buckets_[b].push_back(j);
  };
  label_[s] = 0.0f;
  push(s, 0.0f);
  for (size_t b = 0; b < buckets_.size(); ++b) {
    // Steps from this bucket land in later ones, so it does not grow here
    // (the outer vector may: index, not iterators).
    for (size_t e = 0; e < buckets_[b].size(); ++e) {
      const int i = buckets_[b][e];
      if (dist_[i] >= 0.0f) continue;  // settled from a lower bucket
      const float gi = label_[i];
      dist_[i] = gi;
      const int x = i % w_, y = i / w_;
      const bool inner = x > 0 && y > 0 && x < w_ - 1 && y < h_ - 1;
      for (int k = 0; k < 8; ++k) {
        if (!inner) {
          const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
          if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
        }
        const int j = i + off[k];
        if (dist_[j] >= 0.0f || !passable_[j]) continue;
        const float ng = gi + step[k];
        if (ng >= label_[j]) continue;
        label_[j] = ng;
        push(j, ng);
      }
    }
  }
}

int PathField::coarse_index(Vec2 p, int* cx, int* cy) const {
  *cx = static_cast<int>(std::floor(p.x / cell_m_)) - ox_;
  *cy = static_cast<int>(std::floor(p.y / cell_m_)) - oy_;
  if (*cx < 0 || *cy < 0 || *cx >= w_ || *cy >= h_) return -1;
  return *cy * w_ + *cx;
}

double PathField::distance_to(Vec2 p) const {
  int cx, cy;
  int i = coarse_index(p, &cx, &cy);
  if (i < 0) return -1.0;
  if (dist_[i] >= 0.0f) return dist_[i];
  double best = -1.0;
  for (int ddy = -1; ddy <= 1; ++ddy) {
    for (int ddx = -1; ddx <= 1; ++ddx) {
      int x = cx + ddx, y = cy + ddy;
      if (x < 0 || y < 0 || x >= w_ || y >= h_) continue;
      float d = dist_[y * w_ + x];
      if (d < 0.0f) continue;
      double total = d + cell_m_ * std::hypot(ddx, ddy);
      if (best < 0.0 || total < best) best = total;
    }
  }
  return best;
}

}  // namespace hphs
