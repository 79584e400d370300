#include "planner/navigation/grid_search.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>

namespace hphs {

namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kStep[8] = {1.f, 1.f, 1.f, 1.f, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};

// Where a search from cell `start` may go: traversable cells, and near the
// start also lethal ones the body still fits in, but only on the way out:
// from a lethal cell to one strictly farther from every obstacle (the
// robot can leave the way it came; see CostmapOptions::escape_radius_m).
struct Passable {
  Passable(const Costmap& cm, int start)
      : cm(cm),
        w(cm.map().width()),
        sx(start % w),
        sy(start / w),
        escape(static_cast<int>(cm.options().escape_radius_m / cm.map().resolution())) {}
  // The start cell itself.
  bool operator()(int j) const { return cm.traversable_at(j) || cm.clear_at(j); }
  // A step from cell i to its neighbour j.
  bool operator()(int i, int j) const {
    if (cm.traversable_at(j)) return true;
    int x = j % w, y = j / w;
    return std::abs(x - sx) <= escape && std::abs(y - sy) <= escape && cm.clear_at(j) && !cm.traversable_at(i) &&
           cm.dist2_at(j) > cm.dist2_at(i);
  }
  const Costmap& cm;
  int w, sx, sy, escape;
};

float octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return static_cast<float>(std::max(dx, dy) + (1.41421356 - 1.0) * std::min(dx, dy));
}
}  // namespace

uint64_t GridSearch::key(float f, int index) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return (static_cast<uint64_t>(bits) << 32) | static_cast<uint32_t>(index);
}

void GridSearch::Heap::push(uint64_t k) {
  size_t i = a_.size();
  a_.push_back(k);
  uint64_t* a = a_.data();
  while (i > 0) {
    const size_t up = (i - 1) >> 2;
    if (k >= a[up]) break;
    a[i] = a[up];
    i = up;
  }
  a[i] = k;
}

uint64_t GridSearch::Heap::pop() {
  uint64_t* a = a_.data();
  const uint64_t top = a[0];
  const uint64_t last = a_.back();
  a_.pop_back();
  const size_t n = a_.size();
  if (n == 0) return top;
  size_t i = 0;
  for (;;) {
    const size_t c = 4 * i + 1;
    if (c + 3 < n) {
      // Four children: the least of them without a branch per compare.
      const size_t m01 = a[c + 1] < a[c] ? c + 1 : c;
      const size_t m23 = a[c + 3] < a[c + 2] ? c + 3 : c + 2;
      const size_t m = a[m23] < a[m01] ? m23 : m01;
      if (a[m] >= last) break;
      a[i] = a[m];
      i = m;
      continue;
    }
    if (c >= n) break;
    size_t m = c;
    for (size_t k = c + 1; k < n; ++k) m = a[k] < a[m] ? k : m;
    if (a[m] >= last) break;
    a[i] = a[m];
    i = m;
    break;  // a partial family has no grandchildren
  }
  a[i] = last;
  return top;
}

void GridSearch::prepare(size_t cells) {
  if (g_.size() != cells) {
    g_.assign(cells, 0.0f);
    parent_.assign(cells, -1);
    stamp_.assign(cells, 0);
    search_id_ = 0;
  }
  // Odd stamps: discovered in this search; even (+1): closed.
  search_id_ += 2;
  heap_.clear();
}

bool GridSearch::astar(const Costmap& cm, CellIndex start, CellIndex goal,
                       std::vector<CellIndex>* path) {
  path->clear();
  const OccupancyGrid& map = cm.map();
  if (!map.contains(start) || !map.contains(goal)) return false;
  int s = map.index(start), t = map.index(goal);
  const int w = map.width(), h = map.height();
  const Passable passable(cm, s);
  if (!passable(s) || !cm.traversable_at(t)) return false;
  prepare(static_cast<size_t>(w) * h);
  const uint32_t open = search_id_ - 1, closed = search_id_;
  // The goal in local cells; the heuristic is the octile distance to it.
  const int gx = goal.x - map.origin_x(), gy = goal.y - map.origin_y();
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};  // kDx[k] + kDy[k] * w
  uint32_t* stamp = stamp_.data();
  float* g = g_.data();
  int* parent = parent_.data();
  g[s] = 0.0f;
  parent[s] = -1;
  stamp[s] = open;
  heap_.push(key(octile(goal.x - start.x, goal.y - start.y), s));
  while (!heap_.empty()) {
    const int i = index_of(heap_.pop());
    if (stamp[i] == closed) continue;
    stamp[i] = closed;
    if (i == t) break;
    const int x = i % w, y = i / w;
    // Away from the border no neighbour needs a bounds check.
    const bool inner = x > 0 && y > 0 && x < w - 1 && y < h - 1;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!inner && (nx < 0 || ny < 0 || nx >= w || ny >= h)) continue;
      const int j = i + off[k];
      if (stamp[j] == closed || !passable(i, j)) continue;
      const float ng = g[i] + kStep[k] * (1.0f + cm.extra_cost_at(j));
      if (stamp[j] == open && ng >= g[j]) continue;
      stamp[j] = open;
      g[j] = ng;
      parent[j] = i;
      heap_.push(key(ng + octile(gx - nx, gy - ny), j));
    }
  }
  if (stamp_[t] != closed) return false;
  for (int i = t; i != -1; i = parent_[i]) path->push_back(map.cell_at(i));
  std::reverse(path->begin(), path->end());
  return true;
}

void GridSearch::dijkstra(const Costmap& cm, CellIndex start, double max_distance_m,
                          const std::function<bool(CellIndex, double)>& visit, bool known_free_only) {
  const OccupancyGrid& map = cm.map();
  if (!map.contains(start)) return;
  int s = map.index(start);
  const int w = map.width(), h = map.height();
  const Passable passable(cm, s);
  if (!passable(s)) return;
  const float res = static_cast<float>(map.resolution());
  const float limit = static_cast<float>(max_distance_m / map.resolution());
  prepare(static_cast<size_t>(w) * h);
  const uint32_t open = search_id_ - 1, closed = search_id_;
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  uint32_t* stamp = stamp_.data();
  float* g = g_.data();
  g[s] = 0.0f;
  stamp[s] = open;
  heap_.push(key(0.0f, s));
  while (!heap_.empty()) {
    const int i = index_of(heap_.pop());
    if (stamp[i] == closed) continue;
    stamp[i] = closed;
    if (!visit(map.cell_at(i), g[i] * res)) return;
    const int x = i % w, y = i / w;
    const bool inner = x > 0 && y > 0 && x < w - 1 && y < h - 1;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!inner && (nx < 0 || ny < 0 || nx >= w || ny >= h)) continue;
      const int j = i + off[k];
      if (stamp[j] == closed || !passable(i, j)) continue;
      if (known_free_only && map.state_at(j) != CellState::kFree) continue;
      const float ng = g[i] + kStep[k] * (1.0f + cm.extra_cost_at(j));
      if (ng > limit) continue;
      if (stamp[j] == open && ng >= g[j]) continue;
      stamp[j] = open;
      g[j] = ng;
      heap_.push(key(ng, j));
    }
  }
}

double GridSearch::settled_distance(const Costmap& cm, CellIndex c) const {
  const OccupancyGrid& map = cm.map();
  if (!map.contains(c)) return -1.0;
  int i = map.index(c);
  if (static_cast<size_t>(i) >= stamp_.size() || stamp_[i] != search_id_) return -1.0;
  return g_[i] * map.resolution();
}

bool GridSearch::nearest_traversable(const Costmap& cm, CellIndex c, double radius_m,
                                     CellIndex* out) {
  const OccupancyGrid& map = cm.map();
  int r = static_cast<int>(std::ceil(radius_m / map.resolution()));
  int best_d2 = r * r + 1;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      int d2 = dx * dx + dy * dy;
      if (d2 >= best_d2) continue;
      CellIndex q{c.x + dx, c.y + dy};
      if (!map.contains(q) || !cm.traversable_at(map.index(q))) continue;
      best_d2 = d2;
      *out = q;
    }
  }
  return best_d2 <= r * r;
}

}  // namespace hphs
