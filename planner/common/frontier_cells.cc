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
  for_each_flagged(flags, 0, w * h, [&](int i) {
    if ((*group_of)[i] >= 0) return;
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
  });
  return static_cast<int>(sizes->size());
}

namespace {

// Whether unknown cells lie in a 4-connected region of unknown cells that
// reaches the window's edge, decided on demand: a query floods from its
// cell until the flood meets the edge or a cell already known open (all it
// visited is then open), or runs out (its whole region is closed). The
// depth-first flood reaches the edge in a straight line through the
// unknown margin, so the queries along a map's outline cost a few cells
// each instead of a flood of the whole window (a tenth of an indoor 2 run
// while the end game's looks ran the check every cycle).
class OpenUnknown {
 public:
  explicit OpenUnknown(const OccupancyGrid& map)
      : map_(map), w_(map.width()), h_(map.height()), state_(static_cast<size_t>(w_) * h_, kUnvisited) {}

  // Cell i is unknown and its region reaches the window's edge.
  bool open(int i) {
    if (state_[i] == kUnvisited) flood(i);
    return state_[i] == kOpen;
  }

 private:
  enum : uint8_t { kUnvisited, kOpen, kClosed, kVisiting };
  const OccupancyGrid& map_;
  const int w_, h_;
  std::vector<uint8_t> state_;
  std::vector<int> stack_, visited_;

  bool on_edge(int j) const {
    const int x = j % w_, y = j / w_;
    return x == 0 || y == 0 || x == w_ - 1 || y == h_ - 1;
  }

  void flood(int i) {
    if (map_.state_at(i) != CellState::kUnknown) {
      state_[i] = kClosed;
      return;
    }
    visited_.assign(1, i);
    stack_.assign(1, i);
    state_[i] = kVisiting;
    bool open = on_edge(i);
    while (!stack_.empty() && !open) {
      const int j = stack_.back();
      stack_.pop_back();
      const int x = j % w_, y = j / w_;
      const int next[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& c : next) {
        if (c[0] < 0 || c[1] < 0 || c[0] >= w_ || c[1] >= h_) continue;
        const int k = c[1] * w_ + c[0];
        if (state_[k] == kOpen) {
          open = true;
          break;
        }
        if (state_[k] != kUnvisited || map_.state_at(k) != CellState::kUnknown) continue;
        state_[k] = kVisiting;
        visited_.push_back(k);
        stack_.push_back(k);
        if (on_edge(k)) {
          open = true;
          break;
        }
      }
    }
    for (const int k : visited_) state_[k] = open ? kOpen : kClosed;
  }
};

}  // namespace

void mark_open_edge_groups(const OccupancyGrid& map, const std::vector<uint8_t>& flags, int radius, int min_cells,
                           std::vector<uint8_t>* out, const KnownBounds* known) {
  const int w = map.width(), h = map.height();
  // An edge cell borders a free cell: it lies within one cell of the known
  // cells' box (the window's interior otherwise).
  int x0 = 1, y0 = 1, x1 = w - 2, y1 = h - 2;
  out->assign(static_cast<size_t>(w) * h, 0);
  if (known != nullptr && !known->local_box(map, 1, 1, &x0, &y0, &x1, &y1)) return;
  if (x0 > x1 || y0 > y1) return;
  OpenUnknown open(map);
  // The cells' classes, rows y0 - 1 to y1 + 1 and columns x0 - 1 to x1 + 1
  // (inside the window: x0, y0 >= 1 and x1 <= w - 2, y1 <= h - 2), one byte
  // each: the test below reads every cell of the box nine times.
  const int bw = x1 - x0 + 3;
  std::vector<uint8_t> st(static_cast<size_t>(bw) * (y1 - y0 + 3));
  for (int y = y0 - 1; y <= y1 + 1; ++y) map.classify_span(y * w + x0 - 1, bw, &st[(y - y0 + 1) * bw]);
  constexpr uint8_t kUnknown = static_cast<uint8_t>(CellState::kUnknown);
  constexpr uint8_t kFree = static_cast<uint8_t>(CellState::kFree);
  constexpr uint8_t kOccupied = static_cast<uint8_t>(CellState::kOccupied);
  // The open edge cells, in the box's own raster (n x m): every edge cell
  // lies in it, so grouping them there joins the same cells as over the
  // window. The predicate runs a row at a time without a branch per cell
  // (the compiler vectorises it; the box is mostly known cells), then the
  // region query for the cells that pass.
  const int n = x1 - x0 + 1, m = y1 - y0 + 1;
  std::vector<uint8_t> edge(static_cast<size_t>(n) * m, 0);
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = &st[(y - y0 + 1) * bw + 1];  // row[x - x0] is cell (x, y)
    uint8_t* pass = &edge[static_cast<size_t>(y - y0) * n];
    for (int k = 0; k < n; ++k) {
      const uint8_t* c = row + k;
      // Unknown, a free 4-neighbour (borders_free), no occupied 8-neighbour.
      const uint8_t unknown = c[0] == kUnknown;
      const uint8_t free4 = (c[-1] == kFree) | (c[1] == kFree) | (c[-bw] == kFree) | (c[bw] == kFree);
      const uint8_t occupied8 = (c[-bw - 1] == kOccupied) | (c[-bw] == kOccupied) | (c[-bw + 1] == kOccupied) |
                                (c[-1] == kOccupied) | (c[1] == kOccupied) | (c[bw - 1] == kOccupied) |
                                (c[bw] == kOccupied) | (c[bw + 1] == kOccupied);
      pass[k] = unknown & free4 & (occupied8 ^ 1);
    }
    const int base = (y - y0) * n;
    for_each_flagged(edge, base, base + n, [&](int b) { edge[b] = open.open(y * w + x0 + (b - base)); });
  }
  std::vector<int> group_of, sizes;
  group_frontier_cells(edge, n, m, radius, &group_of, &sizes);
  for_each_flagged(edge, 0, n * m, [&](int b) {
    const int i = (y0 + b / n) * w + x0 + b % n;
    (*out)[i] = flags[i] && sizes[group_of[b]] >= min_cells;
  });
}

}  // namespace hphs
