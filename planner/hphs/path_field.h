// Path distances from the robot over the known free space, on a coarse
// copy of the costmap, for the HPHS arrangement (Eq. 4's first leg) and
// selection (Eq. 5). Ranking frontiers needs distances to within a cell or
// so, not a drivable path; a coarse cell of factor x factor map cells is
// passable when any of its cells is free and traversable. A wall with its
// inflation is wider than a coarse cell's diagonal (0.15 + 2 x 0.35 m
// against 0.42 m at factor 3), so no path leaks through one. Nine times
// fewer cells keep the per-cycle Dijkstra well under a millisecond.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/navigation/best_first.h"
#include "planner/navigation/costmap.h"
#include "sim/core/geometry.h"

namespace hphs {

class PathField {
 public:
  // Brings the coarse grid up to date with the costmap (cheap, every
  // cycle, since changes come per cycle). With `changes` (the map cells
  // whose class changed since the last call) only the coarse cells they can
  // affect are rebuilt; without, or when the map's window or the factor
  // changed, all of them.
  void update(const Costmap& costmap, int factor, const std::vector<CellChange>* changes);
  // Expands from `from` (the Dijkstra, which a caller may run less often).
  void expand(Vec2 from);

  // Path distance (m) from `from` to p's coarse cell, or to its nearest
  // reached 8-neighbour (frontiers sit at the edge of the known space);
  // negative if unreached.
  double distance_to(Vec2 p) const;

 private:
  int factor_ = 3;
  double cell_m_ = 0.3;
  int ox_ = 0, oy_ = 0, w_ = 0, h_ = 0;  // coarse origin (global coarse index) and size
  std::vector<uint8_t> passable_;
  std::vector<float> dist_;   // metres; < 0 unreached
  std::vector<float> label_;  // the search's tentative distances
  std::vector<std::vector<int>> buckets_;
  std::vector<uint8_t> dirty_;    // update(): coarse cells to rebuild (all 0 between calls)
  std::vector<int> dirty_list_;  // the search's queue: cells by distance, half a coarse cell a bucket
  int generation_ = -1;
  // expand()'s source cell, and whether a cell's passability changed (or
  // the grid was laid out anew) since: without either, dist_ stands.
  int source_ = -1;
  bool changed_ = true;
  const OccupancyGrid* map_ = nullptr;
  int coarse_index(Vec2 p, int* cx, int* cy) const;
  void rebuild(const Costmap& cm, int cx0, int cy0, int cx1, int cy1);
};

}  // namespace hphs
