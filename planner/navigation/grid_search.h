// Shortest paths on the costmap: A* to one goal, and a Dijkstra expansion
// that visits cells in order of path distance (for "nearest by path").
// 8-connected, octile step lengths scaled by 1 + the costmap's extra cost.
// Search buffers are kept between calls; a GridSearch is not thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "planner/navigation/costmap.h"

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
  // Open-list entry: (f, cell) packed in one 64-bit key, f's bits above the
  // cell's. f >= 0, and the bits of a non-negative float order as the
  // float does, so the keys order by (f, cell): a strict total order, so any
  // correct priority queue pops the same sequence and the paths do not
  // depend on the heap's shape; and one integer compare, without branches,
  // replaces a float compare and a tie-break.
  static uint64_t key(float f, int index);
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
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> stamp_;
  uint32_t search_id_ = 0;
  Heap heap_;
  void prepare(size_t cells);
};

}  // namespace hphs
