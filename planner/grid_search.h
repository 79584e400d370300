// Shortest paths on the costmap: A* to one goal, and a Dijkstra expansion
// that visits cells in order of path distance (for "nearest by path").
// 8-connected, octile step lengths scaled by 1 + the costmap's extra cost.
// Search buffers are kept between calls; a GridSearch is not thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "planner/costmap.h"

namespace hphs {

class GridSearch {
 public:
  // A* from start to goal over traversable cells. Path in global cells,
  // start first. False if the goal cannot be reached or either end is not
  // traversable.
  bool astar(const Costmap& costmap, CellIndex start, CellIndex goal, std::vector<CellIndex>* path);

  // Dijkstra from start; calls visit(cell, distance_m) for each settled cell
  // in order of distance. visit returns false to stop the expansion. With
  // known_free_only, only free map cells are entered (planners measuring
  // distances inside the known map need not flood the unknown).
  void dijkstra(const Costmap& costmap, CellIndex start, double max_distance_m,
                const std::function<bool(CellIndex, double)>& visit, bool known_free_only = false);

  // After dijkstra(): the path distance (m) of a settled cell, or a
  // negative value if the last expansion did not settle it.
  double settled_distance(const Costmap& costmap, CellIndex c) const;

  // Nearest traversable cell to c within radius_m (by breadth-first rings);
  // false if none.
  static bool nearest_traversable(const Costmap& costmap, CellIndex c, double radius_m,
                                  CellIndex* out);

 private:
  // Open-list entry. Ordered by (f, index): a strict total order, so any
  // correct priority queue pops the same sequence, and the paths do not
  // depend on the heap's shape.
  struct Node {
    float f;
    int index;
    bool operator<(const Node& o) const { return f < o.f || (f == o.f && index < o.index); }
  };
  // A 4-ary min-heap: half the depth of a binary one, and a node's four
  // children share a cache line. (Rejected: std::push_heap / pop_heap, a
  // binary heap whose sift-down was an eighth of the whole process on
  // indoor 2; a radix or bucket queue, which would break ties differently
  // and so change the paths.)
  class Heap {
   public:
    void clear() { a_.clear(); }
    bool empty() const { return a_.empty(); }
    void push(Node n);
    Node pop();

   private:
    std::vector<Node> a_;
  };
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> stamp_;
  uint32_t search_id_ = 0;
  Heap heap_;
  void prepare(size_t cells);
};

}  // namespace hphs
