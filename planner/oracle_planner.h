// The omniscient reference: a planner that knows the ground truth and
// drives a short tour of viewpoints that together see the whole explorable
// region. Its distance is the yardstick for how far each planner is from
// omniscience ("distance / oracle" in the tables).
//
// At the first cycle: candidate viewpoints on a lattice over the region's
// free cells with clearance; each covers the region cells (sampled every
// target_stride cells) in line of sight on the true raster, free cells
// within the mapper's free-space range and walls within the LiDAR's, on the true
// raster; greedy set cover picks viewpoints until cover_fraction of what
// any viewpoint can see is covered; path distances on a coarse clearance
// grid; an open tour from the start by nearest neighbour, 2-opt and Or-opt
// (planner/common/tour.h). Then it drives the tour with the shared
// navigation, skipping a viewpoint once the map knows nearly all it would
// see, and is done at the end of the tour.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/planner.h"
#include "sim/ground_truth.h"

namespace hphs {

struct OracleOptions {
  double viewpoint_spacing_m = 1.0;  // lattice of candidate viewpoints
  double clearance_m = 0.4;          // candidates this far from true obstacles (costmap lethal 0.35 m)
  double sensor_range_m = 30.0;      // walls are seen (and mapped) this far: the LiDAR's range
  double free_range_m = 10.0;        // free space is mapped this far: the mapper's ray-trace cap
  int rays = 360;                    // rays per viewpoint for line of sight
  int target_stride_cells = 2;       // coverage elements: every n-th region cell in x and y
  double cover_fraction = 0.99;      // stop the cover at this share of the coverable elements
  double path_cell_m = 0.3;          // cell of the grid for tour distances
  double skip_unknown_fraction = 0.02;  // skip a viewpoint once the map knows all but this of its cells
};

class OraclePlanner : public Planner {
 public:
  OraclePlanner(const OracleOptions& options, const GroundTruth& truth) : options_(options), truth_(truth) {}
  PlannerDecision plan(const PlannerInput& input) override;
  PlannerDebug debug() const override { return debug_; }

  // The planned tour (viewpoints in visiting order) and its length by the
  // planner's own path distances, after the first cycle.
  const std::vector<Vec2>& tour() const { return tour_; }
  double tour_length_m() const { return tour_length_m_; }

 private:
  OracleOptions options_;
  const GroundTruth& truth_;
  bool planned_ = false;
  std::vector<Vec2> tour_;
  std::vector<std::vector<int>> tour_targets_;  // per viewpoint: the raster cells it covers
  double tour_length_m_ = 0.0;
  size_t next_ = 0;
  bool sent_ = false;
  PlannerDebug debug_;

  void make_tour(Vec2 start);
  bool nothing_left(const OccupancyGrid& map, size_t k) const;
};

}  // namespace hphs
