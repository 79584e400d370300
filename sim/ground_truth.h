// Ground truth for the metrics: the scene rasterised on the map's lattice
// and the explorable region reachable from the start. Only the metrics see
// it; planners never do.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/occupancy_grid.h"
#include "sim/world.h"

namespace hphs {

class GroundTruth {
 public:
  // Rasterises every primitive that crosses [band_lo_m, band_hi_m]: a cell
  // is occupied when its centre lies within half a cell of the footprint,
  // so thin diagonal walls stay closed under a 4-connected flood fill. The
  // free cells 4-connected to the start, plus the occupied cells
  // 8-adjacent to them, form the explorable region.
  GroundTruth(const World& world, double resolution_m, double band_lo_m, double band_hi_m);

  double resolution() const { return resolution_; }
  CellIndex lo() const { return lo_; }  // global index of the raster's first cell
  int width() const { return width_; }
  int height() const { return height_; }
  bool occupied(CellIndex c) const;
  bool in_region(CellIndex c) const;
  const std::vector<CellIndex>& region() const { return region_; }
  double region_area_m2() const { return region_.size() * resolution_ * resolution_; }
  // True if the flood fill reached the raster's edge: the scene is open.
  bool leaks() const { return leaks_; }

  // Region cells the map knows (free or occupied).
  int known_cells(const OccupancyGrid& map) const;
  double completion(const OccupancyGrid& map) const {
    return region_.empty() ? 0.0 : static_cast<double>(known_cells(map)) / region_.size();
  }

 private:
  double resolution_;
  CellIndex lo_;
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> occ_;     // 1 occupied
  std::vector<uint8_t> region_mask_;
  std::vector<CellIndex> region_;
  bool leaks_ = false;
};

}  // namespace hphs
