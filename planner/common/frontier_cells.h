// Dense frontier cells (Orsulic et al. 2019): unknown cells with at least
// min_unknown_neighbours unknown and min_free_neighbours free 8-neighbours,
// kept incrementally, and their grouping. The frontier baseline, TDLE, TARE
// and HPHS's termination check share them.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "planner/common/known_bounds.h"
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
  // Smaller groups are not frontiers: 0.5 m of frontier at 0.1 m cells
  // (explore_lite's). Measured and not kept (frontier, 10 seeds of the
  // paper's scenes; 30 hazards worlds): 2, which lets the mouth of a slit
  // or a shadow pocket count (hazards 16 -> 21 of 30 runs at >= 99 %), but
  // the robot then chases the speckle that range noise keeps flipping on
  // the walls (+7 to +116 % distance); 2 only once no group of 5 is left
  // (the same); and that, only where the unknown side opens into 1 m^2 or
  // more (+7 to +84 %: holes in outer walls open into the unknown outside).
  int min_group_cells = 5;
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

// Calls f(i) for each i in [begin, end) with flags[i] set, in order,
// skipping eight unset cells at a time (flag rasters are mostly zero).
template <class F>
void for_each_flagged(const std::vector<uint8_t>& flags, int begin, int end, const F& f) {
  for (int i = begin; i < end;) {
    uint64_t word;
    if (i + 8 <= end && (std::memcpy(&word, &flags[i], sizeof word), word == 0)) {
      i += 8;
      continue;
    }
    if (flags[i]) f(i);
    ++i;
  }
}

// Groups flagged cells of a w x h raster: cells within `radius` cells
// (Chebyshev) join one group. Writes each cell's group (-1: none) and each
// group's size; returns the number of groups.
int group_frontier_cells(const std::vector<uint8_t>& flags, int w, int h, int radius, std::vector<int>* group_of,
                         std::vector<int>* sizes);

// Whether map cell i (not on the window's edge) has a free 4-neighbour.
inline bool borders_free(const OccupancyGrid& map, int i) {
  const int w = map.width();
  return map.state_at(i - 1) == CellState::kFree || map.state_at(i + 1) == CellState::kFree ||
         map.state_at(i - w) == CellState::kFree || map.state_at(i + w) == CellState::kFree;
}

// For the checks before an exploration is declared done: marks into *out
// (one per map cell) the cells of `flags` that are open edge cells in a
// group (grouped as group_frontier_cells, within `radius`) of at least
// min_cells of them. An open edge cell is one of Yamauchi's frontier
// cells (unknown, with a free 4-neighbour), which keep an edge whole where
// the dense predicate leaves a cell every few (the sparse edge a
// short-range sensor maps at its range cap); it has no occupied
// 8-neighbour (range noise flips cells inside walls, never in the open),
// and the 4-connected region of unknown cells it lies in reaches the map
// window's edge: it goes on into what the map has not reached, and is not
// a pocket the map encloses (the unseen side of a piece of furniture).
// 4-connected, so that unknown cells do not leak through a diagonal
// wall's corners. `known`, when given, bounds the map's known cells (only
// cells within one cell of it are looked at).
void mark_open_edge_groups(const OccupancyGrid& map, const std::vector<uint8_t>& flags, int radius, int min_cells,
                           std::vector<uint8_t>* out, const KnownBounds* known = nullptr);

}  // namespace hphs
