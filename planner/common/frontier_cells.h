// Dense frontier cells (Orsulic et al. 2019): unknown cells with at least
// min_unknown_neighbours unknown and min_free_neighbours free 8-neighbours,
// kept incrementally, and their grouping. The frontier baseline, TDLE, TARE
// and HPHS's termination check share them.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/common/planner.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

struct FrontierCellOptions {
  int min_unknown_neighbours = 3;
  int min_free_neighbours = 3;
  // Cells within this Chebyshev distance join one group. 1 is plain
  // 8-connectivity; the dense predicate leaves one-cell gaps along shallow
  // diagonal boundaries, which 2 bridges.
  int group_radius_cells = 2;
  // Smaller groups are not frontiers. 2, not explore_lite's 0.5 m (5 cells):
  // across an opening narrower than 0.5 m (a slit, the mouth of a shadow
  // pocket behind a thin wall) the dense predicate leaves 1 to 4 cells, so
  // 5 dropped what lies behind every such opening (hazards worlds: 1 to 5 %
  // of the observable area). Single cells stay out (speckle along an edge
  // still collecting misses); slivers no view resolves are the phantom
  // rule's (frontier_rules.h).
  int min_group_cells = 2;
};

// Marks frontier cells of `map` inside [lo, hi] (global, inclusive) into
// flags (one per map cell, row-major over the map window).
void detect_frontier_cells(const OccupancyGrid& map, CellIndex lo, CellIndex hi,
                           const FrontierCellOptions& options, std::vector<uint8_t>* flags);

// Keeps *flags (one per map cell) up to date for the planner's input: all
// of the map after its window grew (*generation tells), otherwise only
// around the cells that changed, or the dirty box. Shared by the planners
// that track dense frontier cells.
void update_frontier_cells(const PlannerInput& in, const FrontierCellOptions& options, int* generation,
                           std::vector<uint8_t>* flags);

// Groups flagged cells of a w x h raster: cells within `radius` cells
// (Chebyshev) join one group. Writes each cell's group (-1: none) and each
// group's size; returns the number of groups.
int group_frontier_cells(const std::vector<uint8_t>& flags, int w, int h, int radius, std::vector<int>* group_of,
                         std::vector<int>* sizes);

}  // namespace hphs
