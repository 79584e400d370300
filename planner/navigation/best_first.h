// The one shortest-path search of the project: a best-first expansion over
// an 8-connected grid of w x h cells, with the step cost, the heuristic and
// what to do with a settled cell given by the caller. With a heuristic it is
// A* (navigation's paths); with none it is Dijkstra (nearest-by-path for the
// frontier planner and TARE, HPHS's path field, the oracle's coarse
// distances). Buffers are kept between searches; not thread-safe.
//
// Ties: the open list orders (f, cell) as one 64-bit key, so cells settle in
// one total order and a path or a distance never depends on the heap's
// shape. Settled distances are the unique fixed point d(j) = min over
// neighbours i of fl(d(i) + step(i, j)) whatever order neighbours are
// tried in (the steps are positive and rounding is monotone), so callers
// may word their step rules freely.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace hphs {

// Neighbour k of a cell is (x + kNeighbourDx[k], y + kNeighbourDy[k]): four
// axis steps, then four diagonals.
inline constexpr int kNeighbourDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
inline constexpr int kNeighbourDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
// The length of step k in cells.
inline constexpr float kNeighbourStep[8] = {1.f, 1.f, 1.f, 1.f, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};

class BestFirst {
 public:
  // Marks every cell of a w x h grid unseen and starts a search from
  // `source` with key h0 (its heuristic; 0 for Dijkstra). Then:
  //   step(i, j, k) -> float: the cost of the step from i to its neighbour j
  //     (direction k), or a negative value where the step is not allowed;
  //   heuristic(x, y) -> float: a lower bound of the cost from cell (x, y)
  //     to the goal;
  //   settle(i, g) -> bool: cell i is settled at cost g; false stops.
  // Costs above max_g are not entered.
  template <class Step, class Heuristic, class Settle>
  void run(int w, int h, int source, float h0, const Step& step, const Heuristic& heuristic, const Settle& settle,
           float max_g = INFINITY);

  // After run(): whether cell i was settled, its cost, and the cell it was
  // reached from (-1 for the source).
  bool settled(int i) const { return static_cast<size_t>(i) < stamp_.size() && stamp_[i] == search_id_; }
  float cost(int i) const { return g_[i]; }
  int parent(int i) const { return parent_[i]; }

 private:
  // (f, cell) packed in one key, f's bits above the cell's: f >= 0, and the
  // bits of a non-negative float order as the float does, so one integer
  // compare orders by f and breaks ties by cell.
  static uint64_t key(float f, int index) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return (static_cast<uint64_t>(bits) << 32) | static_cast<uint32_t>(index);
  }
  static int index_of(uint64_t key) { return static_cast<int>(static_cast<uint32_t>(key)); }
  // A 4-ary min-heap of keys: half the depth of a binary one, and a node's
  // four children share a cache line. (Rejected: std::push_heap / pop_heap
  // on (f, cell) pairs, whose sift-down was an eighth of the whole process
  // on indoor 2; a radix or bucket queue, which needs monotone keys, and
  // the tie-break by cell is not monotone.)
  class Heap {
   public:
    void clear() { a_.clear(); }
    bool empty() const { return a_.empty(); }
    void push(uint64_t k);
    uint64_t pop();

   private:
    std::vector<uint64_t> a_;
  };
  void prepare(size_t cells);

  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> stamp_;  // search_id_ - 1: discovered in this search; search_id_: settled
  uint32_t search_id_ = 0;
  Heap heap_;
};

inline void BestFirst::Heap::push(uint64_t k) {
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

inline uint64_t BestFirst::Heap::pop() {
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

inline void BestFirst::prepare(size_t cells) {
  if (g_.size() != cells) {
    g_.assign(cells, 0.0f);
    parent_.assign(cells, -1);
    stamp_.assign(cells, 0);
    search_id_ = 0;
  }
  search_id_ += 2;
  heap_.clear();
}

template <class Step, class Heuristic, class Settle>
void BestFirst::run(int w, int h, int source, float h0, const Step& step, const Heuristic& heuristic,
                    const Settle& settle, float max_g) {
  prepare(static_cast<size_t>(w) * h);
  const uint32_t open = search_id_ - 1, closed = search_id_;
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};  // kNeighbourDx[k] + kNeighbourDy[k] * w
  uint32_t* stamp = stamp_.data();
  float* g = g_.data();
  int* parent = parent_.data();
  g[source] = 0.0f;
  parent[source] = -1;
  stamp[source] = open;
  heap_.push(key(h0, source));
  while (!heap_.empty()) {
    const int i = index_of(heap_.pop());
    if (stamp[i] == closed) continue;
    stamp[i] = closed;
    if (!settle(i, g[i])) return;
    const int x = i % w, y = i / w;
    // Away from the border no neighbour needs a bounds check.
    const bool inner = x > 0 && y > 0 && x < w - 1 && y < h - 1;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
      if (!inner && (nx < 0 || ny < 0 || nx >= w || ny >= h)) continue;
      const int j = i + off[k];
      if (stamp[j] == closed) continue;
      const float c = step(i, j, k);
      if (c < 0.0f) continue;
      const float ng = g[i] + c;
      if (ng > max_g) continue;
      if (stamp[j] == open && ng >= g[j]) continue;
      stamp[j] = open;
      g[j] = ng;
      parent[j] = i;
      heap_.push(key(ng + heuristic(nx, ny), j));
    }
  }
}

}  // namespace hphs
