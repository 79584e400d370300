#include "planner/common/frontier_cells.h"

#include <algorithm>

namespace hphs {

void detect_frontier_cells(const OccupancyGrid& map, CellIndex lo, CellIndex hi,
                           const FrontierCellOptions& o, std::vector<uint8_t>* flags) {
  const int w = map.width(), h = map.height();
  int x0 = std::max(0, lo.x - map.origin_x()), y0 = std::max(0, lo.y - map.origin_y());
  int x1 = std::min(w - 1, hi.x - map.origin_x()), y1 = std::min(h - 1, hi.y - map.origin_y());
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      int i = y * w + x;
      uint8_t f = 0;
      if (map.state_at(i) == CellState::kUnknown && x > 0 && y > 0 && x < w - 1 && y < h - 1) {
        int unknown = 0, free = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            CellState s = map.state_at(i + dy * w + dx);
            unknown += s == CellState::kUnknown;
            free += s == CellState::kFree;
          }
        }
        f = unknown >= o.min_unknown_neighbours && free >= o.min_free_neighbours;
      }
      (*flags)[i] = f;
    }
  }
}

void update_frontier_cells(const PlannerInput& in, const FrontierCellOptions& o, int* generation,
                           std::vector<uint8_t>* flags) {
  const OccupancyGrid& map = *in.map;
  if (*generation != map.generation() || flags->size() != static_cast<size_t>(map.width()) * map.height()) {
    *generation = map.generation();
    flags->assign(static_cast<size_t>(map.width()) * map.height(), 0);
    detect_frontier_cells(map, {map.origin_x(), map.origin_y()},
                          {map.origin_x() + map.width() - 1, map.origin_y() + map.height() - 1}, o, flags);
  } else if (in.changes != nullptr) {
    // A cell's predicate depends on its 3 x 3 block: revisit around each change.
    for (const CellChange& c : *in.changes) {
      detect_frontier_cells(map, {c.cell.x - 1, c.cell.y - 1}, {c.cell.x + 1, c.cell.y + 1}, o, flags);
    }
  } else {
    detect_frontier_cells(map, {in.dirty_lo.x - 1, in.dirty_lo.y - 1}, {in.dirty_hi.x + 1, in.dirty_hi.y + 1}, o,
                          flags);
  }
}

int group_frontier_cells(const std::vector<uint8_t>& flags, int w, int h, int radius, std::vector<int>* group_of,
                         std::vector<int>* sizes) {
  group_of->assign(flags.size(), -1);
  sizes->clear();
  std::vector<int> stack;
  for (int i = 0; i < w * h; ++i) {
    if (!flags[i] || (*group_of)[i] >= 0) continue;
    const int g = static_cast<int>(sizes->size());
    int n = 0;
    stack.assign(1, i);
    (*group_of)[i] = g;
    while (!stack.empty()) {
      int j = stack.back();
      stack.pop_back();
      ++n;
      int x = j % w, y = j / w;
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          int k = yy * w + xx;
          if (flags[k] && (*group_of)[k] < 0) {
            (*group_of)[k] = g;
            stack.push_back(k);
          }
        }
      }
    }
    sizes->push_back(n);
  }
  return static_cast<int>(sizes->size());
}

namespace {

// Per map cell, whether it lies in a 4-connected region of unknown cells
// that reaches the window's edge.
std::vector<uint8_t> open_unknown(const OccupancyGrid& map) {
  const int w = map.width(), h = map.height();
  std::vector<int> region_of(static_cast<size_t>(w) * h, -1);
  std::vector<uint8_t> region_open;
  std::vector<int> stack;
  for (int i = 0; i < w * h; ++i) {
    if (region_of[i] >= 0 || map.state_at(i) != CellState::kUnknown) continue;
    const int r = static_cast<int>(region_open.size());
    bool open = false;
    region_of[i] = r;
    stack.assign(1, i);
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      const int x = j % w, y = j / w;
      open = open || x == 0 || y == 0 || x == w - 1 || y == h - 1;
      const int next[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& c : next) {
        if (c[0] < 0 || c[1] < 0 || c[0] >= w || c[1] >= h) continue;
        const int k = c[1] * w + c[0];
        if (region_of[k] < 0 && map.state_at(k) == CellState::kUnknown) {
          region_of[k] = r;
          stack.push_back(k);
        }
      }
    }
    region_open.push_back(open ? 1 : 0);
  }
  std::vector<uint8_t> out(region_of.size(), 0);
  for (size_t i = 0; i < out.size(); ++i) out[i] = region_of[i] >= 0 && region_open[region_of[i]];
  return out;
}

}  // namespace

void mark_open_edge_groups(const OccupancyGrid& map, const std::vector<uint8_t>& flags, int radius, int min_cells,
                           std::vector<uint8_t>* out) {
  const int w = map.width(), h = map.height();
  const std::vector<uint8_t> open = open_unknown(map);
  std::vector<uint8_t> edge(open.size(), 0);
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      const int i = y * w + x;
      bool e = open[i] && borders_free(map, i);
      for (int dy = -1; dy <= 1 && e; ++dy) {
        for (int dx = -1; dx <= 1 && e; ++dx) e = map.state_at(i + dy * w + dx) != CellState::kOccupied;
      }
      edge[i] = e;
    }
  }
  std::vector<int> group_of, sizes;
  group_frontier_cells(edge, w, h, radius, &group_of, &sizes);
  out->assign(edge.size(), 0);
  for (int i = 0; i < w * h; ++i) (*out)[i] = flags[i] && edge[i] && sizes[group_of[i]] >= min_cells;
}

}  // namespace hphs
