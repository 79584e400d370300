// Ground truth for the metrics: the scene rasterised on the map's lattice,
// the free region connected to the start, and the observable region: what a
// robot of this size and sensor could ever map. Only the metrics and the
// oracle see it; planners never do.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/core/geometry.h"
#include "sim/core/occupancy_grid.h"
#include "sim/core/ray_tree.h"
#include "sim/truth/world.h"

namespace hphs {

// What the observable region depends on: the robot's body and the sensor.
struct GroundTruthOptions {
  double resolution_m = 0.1;
  double band_lo_m = 0.1;  // the LiDAR's mapping band (what the 2-D map shows)
  double band_hi_m = 0.8;
  // The robot's body: a disc of this radius spanning [body_lo_m, body_hi_m].
  // robot_radius_m <= 0 skips the observability sweep: the observable region
  // is then the free region (the old reference; unit tests of the raster).
  double robot_radius_m = 0.0;
  double body_lo_m = 0.1;
  double body_hi_m = 0.75;
  double mapping_range_m = 10.0;  // the mapper's range (free space and returns)
  // Viewpoints of the sweep: reachable cells on a lattice of this spacing;
  // rays per viewpoint (the runner passes the LiDAR's columns per turn, so
  // that the reference does not resolve what the sensor cannot). With
  // sweep_boundary, every other cell of the reachable region's boundary too:
  // poses that graze obstacles, which navigation's goal tolerance never
  // brings the robot to (on the hazards worlds that made the reference see
  // 1 to 2 % more through slits than any planner could map, so it is off).
  double sweep_spacing_m = 0.3;
  int sweep_rays = 360;
  bool sweep_boundary = false;
};

// What a map got wrong (GroundTruth::map_accuracy()): the fraction of its
// occupied cells within a distance of a true surface, and of its free
// cells that are truly free. 1 each for a map with no such cells.
struct MapAccuracy {
  double occupied = 1.0, free = 1.0;
  int occupied_cells = 0, free_cells = 0;
};

class GroundTruth {
 public:
  // Rasterises every primitive that crosses the band: a cell is occupied when
  // its centre lies within half a cell of the footprint, so thin diagonal
  // walls stay closed under a 4-connected flood fill.
  //
  // The free region: free cells 4-connected to the start, plus the occupied
  // cells 8-adjacent to them (what the old completion measured against).
  //
  // The observable region (what completion measures against):
  //  1. the reachable configuration space: cells whose centre is farther than
  //     robot_radius_m from every primitive that crosses the body's height
  //     range, 4-connected to the start's cell;
  //  2. from viewpoints among the reachable cells (a lattice, see
  //     GroundTruthOptions), rays on the band raster up to mapping_range_m:
  //     every cell a ray crosses, up to and including the first occupied
  //     one, is observable;
  //  3. occupied cells 8-adjacent to an observable free cell are observable
  //     too (the mapper's hits land there).
  // The sweep samples viewpoints, so it slightly under-estimates what a
  // robot driving everywhere could see: completion can only err upwards by
  // the few cells only an unsampled pose sees.
  explicit GroundTruth(const World& world, const GroundTruthOptions& options);
  // The raster and the free region only (observable = free region).
  GroundTruth(const World& world, double resolution_m, double band_lo_m, double band_hi_m);

  double resolution() const { return resolution_; }
  CellIndex lo() const { return lo_; }  // global index of the raster's first cell
  int width() const { return width_; }
  int height() const { return height_; }
  bool occupied(CellIndex c) const;

  // The observable region (see above).
  bool in_region(CellIndex c) const;
  const std::vector<CellIndex>& region() const { return region_; }
  double region_area_m2() const { return region_.size() * resolution_ * resolution_; }
  // The free region connected to the start (with its walls).
  bool in_free_region(CellIndex c) const { return mask_at(free_mask_, c); }
  const std::vector<CellIndex>& free_region() const { return free_region_; }
  double free_area_m2() const { return free_region_.size() * resolution_ * resolution_; }
  // Reachable robot centres (configuration space, step 1 above).
  bool reachable(CellIndex c) const { return mask_at(reach_mask_, c); }
  int reachable_cells() const { return reachable_cells_; }

  // True if the free flood fill reached the raster's edge: the scene is open;
  // leak_point() is the centre of the first edge cell it reached.
  bool leaks() const { return leaks_; }
  Vec2 leak_point() const { return leak_point_; }

  // The map against the raster: an occupied map cell is right when a
  // surface cell (occupied, with a 4-neighbour that is not) lies within
  // `surface_m` of it, centre to centre; a free map cell when the raster's
  // cell is not occupied.
  MapAccuracy map_accuracy(const OccupancyGrid& map, double surface_m) const;

  // Region cells the map knows (free or occupied).
  int known_cells(const OccupancyGrid& map) const { return count_known(map, region_); }
  int known_free_cells(const OccupancyGrid& map) const { return count_known(map, free_region_); }
  double completion(const OccupancyGrid& map) const {
    return region_.empty() ? 0.0 : static_cast<double>(known_cells(map)) / region_.size();
  }
  double completion_free(const OccupancyGrid& map) const {
    return free_region_.empty() ? 0.0 : static_cast<double>(known_free_cells(map)) / free_region_.size();
  }

 private:
  double resolution_;
  CellIndex lo_;
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> occ_;  // 1 occupied in the band
  std::vector<uint8_t> free_mask_, region_mask_, reach_mask_;
  std::vector<CellIndex> free_region_, region_;
  int reachable_cells_ = 0;
  bool leaks_ = false;
  Vec2 leak_point_;

  void rasterise(const World& world, double lo_m, double hi_m, double within_m, std::vector<uint8_t>* out) const;
  void flood_free(const World& world);
  void sweep(const World& world, const GroundTruthOptions& o);
  // The sweep's rays (a tree of cell offsets, sim/core/ray_tree.h) from
  // every reachable cell on the lattice of this step, marked into seen
  // (one byte per window cell); pad: more cells than the rays reach.
  void replay_lattice(const std::vector<RayTreeNode>& tree, int step, int pad, std::vector<uint8_t>* seen) const;
  bool mask_at(const std::vector<uint8_t>& m, CellIndex c) const {
    int x = c.x - lo_.x, y = c.y - lo_.y;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
    return m[static_cast<size_t>(y) * width_ + x] != 0;
  }
  static int count_known(const OccupancyGrid& map, const std::vector<CellIndex>& cells);
};

// The number of region cells (and free-region cells) a map knows, kept up
// to date from the mapper's change lists (Mapper::last_changes) instead of
// recounted over the region: a change touches one cell, a recount every
// region cell (0.4 ms a simulated second on indoor 2, growing with the
// area). It must see every insert's changes, from the map's first insert.
class KnownCount {
 public:
  explicit KnownCount(const GroundTruth& truth) : truth_(&truth) {}
  void apply(const std::vector<CellChange>& changes) {
    for (const CellChange& c : changes) {
      const int d = (c.after != CellState::kUnknown) - (c.before != CellState::kUnknown);
      if (d == 0) continue;
      if (truth_->in_region(c.cell)) region_ += d;
      if (truth_->in_free_region(c.cell)) free_ += d;
    }
  }
  // Counts afresh: for a consumer that was not given every change.
  void recount(const OccupancyGrid& map) {
    region_ = truth_->known_cells(map);
    free_ = truth_->known_free_cells(map);
  }
  int region_cells() const { return region_; }      // == truth.known_cells(map)
  int free_region_cells() const { return free_; }   // == truth.known_free_cells(map)

 private:
  const GroundTruth* truth_;
  int region_ = 0, free_ = 0;
};

}  // namespace hphs
