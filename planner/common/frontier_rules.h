// The rule every planner applies before it treats a place as a frontier:
// unknown space the robot has looked at, from within range and in line of
// sight through free cells, several times from different places, without
// it changing, is not a frontier (a "phantom"). Such cells are the never
// seen interior of a solid box, block or cylinder (free cells along its
// outline, holes in the outline mapped at grazing angles, border cells
// nothing can reach into) or a sliver inside a wall: no view reaches them,
// so driving to them gains nothing, and the robot would chase them forever.
//
// Decided from the robot's map alone (planners never read the ground
// truth): each cycle, rays are cast through the map from the robot; the
// first non-free cell a ray meets within view_range_m, if unknown, was
// looked at. Views count once per "epoch" (the robot moved epoch_move_m
// since the last one), so a robot standing still does not condemn what it
// merely cannot see yet. Rejected: a purely geometric test (an unknown
// component enclosed by occupied cells): grazing holes in an outline are
// as wide as doorways, and a closet behind a door is enclosed too.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/core/geometry.h"
#include "sim/core/occupancy_grid.h"
#include "sim/core/ray_tree.h"

namespace hphs {

struct PhantomOptions {
  bool enabled = true;
  double view_range_m = 4.0;   // looks count within this (the LiDAR's 1 deg columns are 7 cm apart there)
  int rays = 720;              // rays cast per cycle over the full circle
  double epoch_move_m = 0.25;  // the robot moved this far: a new view epoch
  int views = 4;               // looked at in this many epochs and still unknown: a phantom
};

class PhantomFrontiers {
 public:
  explicit PhantomFrontiers(const PhantomOptions& options = {}) : options_(options) {}

  // Once per planner cycle, after the map took the latest scan.
  void update(const OccupancyGrid& map, Vec2 sensor);

  // An unknown cell the robot looked at often enough without a change.
  bool phantom_cell(const OccupancyGrid& map, CellIndex c) const;
  // The same by map index (map as given to the last update()).
  bool phantom_at(int i) const { return options_.enabled && i >= 0 && static_cast<size_t>(i) < views_.size() &&
                                        views_[i] >= options_.views; }
  // A frontier point: false unless the window of +-half_m around p holds
  // unknown cells next to free ones and every one of them is a phantom.
  bool phantom_point(const OccupancyGrid& map, Vec2 p, double half_m) const;

  const PhantomOptions& options() const { return options_; }

 private:
  PhantomOptions options_;
  int generation_ = -1;
  int origin_x_ = 0, origin_y_ = 0, width_ = 0, height_ = 0;
  std::vector<uint8_t> views_;   // epochs each cell was looked at in while unknown
  std::vector<uint32_t> epoch_;  // the last epoch it was counted in
  uint32_t current_ = 1;
  bool has_anchor_ = false;
  Vec2 anchor_;                  // where the current epoch began
  std::vector<RayTreeNode> tree_;  // the looks' rays from the robot's cell, merged
  double tree_range_cells_ = -1.0;
  void fit(const OccupancyGrid& map);
};

}  // namespace hphs
