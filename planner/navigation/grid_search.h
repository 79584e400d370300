// Shortest paths on the costmap: A* to one goal, and a Dijkstra expansion
// that visits cells in order of path distance (for "nearest by path").
// 8-connected, octile step lengths scaled by 1 + the costmap's extra cost;
// both are the project's one search (BestFirst) with the costmap's rules.
// Search buffers are kept between calls; a GridSearch is not thread-safe.
#pragma once

#include <functional>
#include <vector>

#include "planner/navigation/best_first.h"
#include "planner/navigation/costmap.h"

namespace hphs {

class GridSearch {
 public:
  // A* from start to goal over traversable cells. Path in global cells,
  // start first. False if the goal cannot be reached or either end is not
  // traversable.
  // `trail` (one per map cell, or null): cells the robot's centre has been
  // on, passable too unless the map now holds an obstacle there (the body
  // fitted there once; the map may have closed the passage since).
  bool astar(const Costmap& costmap, CellIndex start, CellIndex goal, std::vector<CellIndex>* path,
             const std::vector<uint8_t>* trail = nullptr);

  // Dijkstra from start; calls visit(cell, distance_m) for each settled cell
  // in order of distance. visit returns false to stop the expansion. With
  // known_free_only, only free map cells are entered (planners measuring
  // distances inside the known map need not flood the unknown).
  void dijkstra(const Costmap& costmap, CellIndex start, double max_distance_m,
                const std::function<bool(CellIndex, double)>& visit, bool known_free_only = false);

  // Every cell a search from start may enter (the same steps as dijkstra()
  // and astar()), each once, breadth first, without costs: what is
  // reachable, where its order and distances do not matter. visit returns
  // false to stop.
  void reachable(const Costmap& costmap, CellIndex start, const std::function<bool(CellIndex)>& visit);

  // After dijkstra(): the path distance (m) of a settled cell, or a
  // negative value if the last expansion did not settle it.
  double settled_distance(const Costmap& costmap, CellIndex c) const;

  // Nearest traversable cell to c within radius_m (Euclidean) whose
  // straight line to c crosses no occupied cell (not through a wall);
  // false if none.
  static bool nearest_traversable(const Costmap& costmap, CellIndex c, double radius_m,
                                  CellIndex* out);

  // Where a search from the robot at p starts: p's cell where the robot
  // may stand (clear), else the nearest traversable cell within 1 m (it
  // grazed into the inflation). False if p lies outside the map or the
  // robot is boxed in (recovery's turn).
  static bool start_near(const Costmap& costmap, Vec2 p, CellIndex* start);

 private:
  BestFirst search_;
  std::vector<uint32_t> reached_;  // reachable() and astar()'s flood from the goal: stamp per cell
  uint32_t reach_id_ = 0;
  std::vector<int> queue_;
  // A new stamp for a flood over a window of `cells` cells: reached_[i] ==
  // reach_id_ afterwards means this flood reached cell i.
  void new_flood(size_t cells);
};

}  // namespace hphs
