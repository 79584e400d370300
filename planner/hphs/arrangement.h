// HPHS subregion segmentation and arrangement (paper, Sec. III-C).
//
// The known map's bounding box is split into n_w x n_h cells that grow with
// the map; cells holding frontiers take part. Their visiting order G*
// maximises Eq. 3,
//   Rev(G) = exp(-lambda2 * DTW(G, G_prev)) * sum_i exp(-lambda1 * D_i),
// with D_i of Eq. 4 the cumulative distance robot -> c_0 -> ... -> c_i, the
// first leg weighted by lambda3.
#pragma once

#include <vector>

#include "planner/common/dtw.h"
#include "sim/core/geometry.h"

namespace hphs {

struct ArrangementOptions {
  int initial_cells = 3;          // n_w = n_h at the start (published code)
  double max_cell_size_m = 10.0;  // a side longer than this adds a row/column (one per cycle)
  double lambda1 = 0.1;           // Eq. 3, distance decay (published code)
  double lambda2 = 0.3;           // Eq. 3, DTW weight; 0 switches DTW off (published code)
  double lambda3 = 3.0;           // Eq. 4, weight of the first leg (published code)
  int exact_count = 5;            // K: the K nearest subregions are ordered exactly (K! orders)
  // Ours, off by default: order every subregion by the shortest open tour
  // from the robot (nearest neighbour, 2-opt, Or-opt) instead of Eq. 3.
  // Eq. 3's decaying sum favours the nearest subregions and leaves far
  // remnants for last; a tour weighs the trip back to them.
  bool tour = false;
};

struct Subregion {
  Box2 box;
  Vec2 center;
  int frontiers = 0;
};

// The grid over `bounds`, with n_w x n_h cells.
std::vector<Subregion> segment(const Box2& bounds, int n_w, int n_h);

// Eq. 3 for one order of centres. first_leg (optional): the robot's
// distance to order[0] to use instead of the Euclidean one (a path distance).
double revenue(const std::vector<Vec2>& order, Vec2 robot, const std::vector<Vec2>& previous,
               const ArrangementOptions& o, double first_leg = -1.0);

// The best order of `centres` (indices into it). With more than
// exact_count candidates, the exact_count nearest to the robot are ordered
// by exhaustive search over their permutations and the rest follow by
// nearest neighbour from the last; only the first entry decides where the
// robot goes next, and Eq. 3's exponential decay makes far subregions
// contribute little.
// first_leg (optional, one per centre): the robot's path distance to each
// subregion, used for Eq. 4's first leg and to pick the K nearest.
// With o.tour: the open tour's order (first_leg as above; centre to
// centre Euclidean), no DTW.
std::vector<int> arrange(const std::vector<Vec2>& centres, Vec2 robot, const std::vector<Vec2>& previous,
                         const ArrangementOptions& o, const std::vector<double>& first_leg = {});

}  // namespace hphs
