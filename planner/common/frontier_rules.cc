#include "planner/common/frontier_rules.h"

#include "sim/core/ray_tree.h"

#include <algorithm>
#include <cmath>

namespace hphs {

void PhantomFrontiers::fit(const OccupancyGrid& map) {
  if (generation_ == map.generation() && width_ == map.width() && height_ == map.height()) return;
  // The window moved or grew: carry the counts over, cell by cell.
  std::vector<uint8_t> views(static_cast<size_t>(map.width()) * map.height(), 0);
  std::vector<uint32_t> epoch(views.size(), 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const CellIndex c{origin_x_ + x, origin_y_ + y};
      if (!map.contains(c)) continue;
      views[map.index(c)] = views_[y * width_ + x];
      epoch[map.index(c)] = epoch_[y * width_ + x];
    }
  }
  views_.swap(views);
  epoch_.swap(epoch);
  generation_ = map.generation();
  origin_x_ = map.origin_x();
  origin_y_ = map.origin_y();
  width_ = map.width();
  height_ = map.height();
}

void PhantomFrontiers::update(const OccupancyGrid& map, Vec2 sensor) {
  if (!options_.enabled) return;
  fit(map);
  if (!has_anchor_ || distance(sensor, anchor_) >= options_.epoch_move_m) {
    has_anchor_ = true;
    anchor_ = sensor;
    ++current_;
  }
  const CellIndex from = map.cell_of(sensor);
  if (!map.contains(from)) return;
  const double range_cells = options_.view_range_m / map.resolution();
  if (range_cells != tree_range_cells_) {
    // The rays' Bresenham lines, as offsets from the robot's cell (a line's
    // cells depend only on its end's offset), merged into one tree.
    std::vector<std::vector<CellIndex>> rays(options_.rays);
    for (int k = 0; k < options_.rays; ++k) {
      const double a = 2.0 * kPi * k / options_.rays;
      const CellIndex to{static_cast<int>(std::lround(range_cells * std::cos(a))),
                         static_cast<int>(std::lround(range_cells * std::sin(a)))};
      walk_line({0, 0}, to, [&](CellIndex c) {
        if (c != CellIndex{0, 0}) rays[k].push_back(c);
        return true;
      });
    }
    tree_ = build_ray_tree(rays);
    tree_range_cells_ = range_cells;
  }
  // Each ray walks free cells; the first cell that is not free (or outside
  // the map) ends the look, for every ray through it.
  const int n = static_cast<int>(tree_.size());
  for (int q = 0; q < n;) {
    const CellIndex c{from.x + tree_[q].offset.x, from.y + tree_[q].offset.y};
    if (!map.contains(c)) {
      q = tree_[q].skip;
      continue;
    }
    const int i = map.index(c);
    const CellState s = map.state_at(i);
    if (s == CellState::kFree) {
      ++q;
      continue;
    }
    if (s == CellState::kUnknown && epoch_[i] != current_) {
      epoch_[i] = current_;
      if (views_[i] < 255) ++views_[i];
    }
    q = tree_[q].skip;
  }
}

bool PhantomFrontiers::phantom_cell(const OccupancyGrid& map, CellIndex c) const {
  if (!options_.enabled || !map.contains(c) || map.state(c) != CellState::kUnknown) return false;
  return phantom_at(map.index(c));
}

bool PhantomFrontiers::phantom_point(const OccupancyGrid& map, Vec2 p, double half_m) const {
  if (!options_.enabled) return false;
  const CellIndex c = map.cell_of(p);
  const int r = std::max(1, static_cast<int>(std::lround(half_m / map.resolution())));
  bool any = false;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex q{c.x + dx, c.y + dy};
      if (!map.contains(q) || map.state(q) != CellState::kUnknown) continue;
      bool borders_free = false;
      for (int k = 0; k < 4 && !borders_free; ++k) {
        static constexpr int kX[4] = {1, -1, 0, 0}, kY[4] = {0, 0, 1, -1};
        borders_free = map.state({q.x + kX[k], q.y + kY[k]}) == CellState::kFree;
      }
      if (!borders_free) continue;
      if (!phantom_at(map.index(q))) return false;
      any = true;
    }
  }
  return any;
}

}  // namespace hphs
