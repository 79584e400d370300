// The map inflated by the robot's footprint, shared by navigation and the
// planners that need path distances.
//
// Per cell: the distance to the nearest occupied cell (capped), from which
// "lethal" (the robot's centre cannot be there) and a soft cost that keeps
// paths off the walls follow. It is updated incrementally: only around the
// cells the mapper touched since the last update.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "sim/core/occupancy_grid.h"

namespace hphs {

struct CostmapOptions {
  double lethal_radius_m = 0.35;  // robot radius plus a safety margin
  double soft_radius_m = 0.8;     // beyond lethal, cost decays to zero here
  double soft_cost = 4.0;         // extra cost (in cells of travel) at the lethal edge; it keeps
                                  // rising inside the lethal zone (escape paths leave it quickly)
  double unknown_cost = 0.5;      // extra cost factor per step through unknown
  // Around the robot, searches may also enter cells that are lethal but
  // physically clear (farther than the body radius from any obstacle): the
  // robot stands there, so it can leave the way it came. Without it a
  // robot that grazed into a narrow spot is boxed in by its own margin.
  // Only to leave: a search steps from a lethal cell only to one farther
  // from every obstacle (GridSearch), so no path travels along inside
  // the lethal zone. (Rejected: the old rule, any clear cell within the
  // radius at no soft cost; paths hugged corners for the first metre of
  // every re-plan.)
  double body_radius_m = 0.3;
  double escape_radius_m = 1.0;
};

class Costmap {
 public:
  explicit Costmap(const CostmapOptions& options) : options_(options) {}

  // Brings the costmap up to date with `map`, after the map changed inside
  // [dirty_lo, dirty_hi] (global cells); a window change recomputes all.
  void update(const OccupancyGrid& map, CellIndex dirty_lo, CellIndex dirty_hi);
  // The same from the list of cells whose class changed: a new obstacle
  // stamps its disc, a vanished one recomputes its neighbourhood, any other
  // change touches one cell. Much cheaper than a box per scan.
  void update(const OccupancyGrid& map, const std::vector<CellChange>& changes);

  const OccupancyGrid& map() const { return *map_; }
  const CostmapOptions& options() const { return options_; }
  bool lethal_at(int i) const { return dist2_[i] <= lethal2_; }
  bool lethal(CellIndex c) const { return !map_->contains(c) || lethal_at(map_->index(c)); }
  // Extra step cost multiplier for entering cell i (>= 0).
  float extra_cost_at(int i) const { return extra_[i]; }
  bool traversable_at(int i) const { return !lethal_at(i); }
  // Physically clear of obstacles (the body fits), even if lethal.
  bool clear_at(int i) const { return dist2_[i] > body2_; }
  // Squared distance (in cells) from cell i to the nearest occupied cell,
  // capped just beyond soft_radius_m.
  int dist2_at(int i) const { return dist2_[i]; }

 private:
  CostmapOptions options_;
  const OccupancyGrid* map_ = nullptr;
  int generation_ = -1;
  int lethal2_ = 0, soft_cells_ = 0, body2_ = 0;
  std::vector<uint16_t> dist2_;  // squared cell distance to nearest occupied, capped
  std::vector<uint16_t> squares_;    // k^2 for k in [-soft_cells_, soft_cells_] (lower_row)
  std::vector<uint8_t> row_states_;  // recompute()'s classes of one row of sources
  std::vector<float> soft_by_d2_;    // refresh_extra()'s soft cost per squared distance < soft_cells_^2
  std::pair<int, double> soft_key_{-1, 0.0};  // the lethal2_ and soft_cost it was made for
  std::vector<float> extra_;
  void recompute(CellIndex lo, CellIndex hi);
  void lower_row(uint16_t* row, int xa, int xb, int x, int dy2);
  void refresh_extra(int x0, int y0, int x1, int y1);
  bool prepare(const OccupancyGrid& map);
};

}  // namespace hphs
