// A scan-matching front end: the pose at which a scan's 2-D slice fits the
// robot's own map best, near the odometry's prediction. No loop closure:
// it corrects drift scan to map, as a real robot's SLAM front end does.
//
// Two stages, after Olson's real-time correlative scan matching (ICRA
// 2009; Cartographer's RealTimeCorrelativeScanMatcher follows it) and
// Hector SLAM's Gauss-Newton refinement (Kohlbrecher et al., SSRR 2011):
//  1. Correlative search: every pose of a window around the prediction,
//     one map cell apart in x and y and `angular_step_deg` apart in
//     heading, scored by the mean occupancy probability of the cells the
//     scan's returns fall into. Rotating the points once per heading makes
//     each translation a shift of cell indices.
//  2. Refinement: Gauss-Newton on sum_i (1 - M(S_i(xi)))^2, M the bilinear
//     interpolation of the occupancy probability and S_i the i-th return
//     under pose xi (Hector's Eq. 7-13), from the best search pose; on a
//     finer map of the same scans when one is given (coarse to fine, as
//     Hector's map pyramid), which takes out most of the bias the 0.1 m
//     lattice leaves (app/config.h, refine_resolution_m).
// Both stages weigh the fit against the distance from the prediction, as
// Cartographer's scan matchers do (translation and rotation residuals of
// its CeresScanMatcher2D, the delta cost of its correlative matcher):
//     cost(xi) = 1/N sum_i (1 - M(S_i(xi)))^2
//              + (w_t |t(xi) - t_pred|)^2 + (w_r (yaw(xi) - yaw_pred))^2
// and the search ranks its poses by mean M minus the same two terms. A
// scan whose returns fit equally well along a direction (a straight
// corridor, a long wall) then stays where the odometry put it instead of
// sliding along it, scan after scan, through the map it has just drawn.
// A return lies half a cell behind the measured surface, where the mapper
// puts its hit.
#pragma once

#include "sim/core/geometry.h"
#include "sim/core/scan.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

struct ScanMatcherOptions {
  double linear_window_m = 0.3;     // search +- at least this in x and y around the prediction (m)
  double angular_window_deg = 6.0;  // ... and +- at least this in heading (deg)
  // The windows widen to this many sigmas of the drift the odometry
  // expects since the last match (position_sigma_m, heading_sigma_rad
  // below), up to the caps: a fast robot drifts further between two
  // scans than a fixed window holds (AMCL's default alphas at 2 m/s: a
  // heading sigma of 3.2 deg per 0.1 s scan, so a +-6 deg window misses
  // one scan in sixteen). 0: the fixed windows above.
  double window_sigmas = 3.0;
  double max_linear_window_m = 1.0;
  double max_angular_window_deg = 30.0;
  double angular_step_deg = 0.5;    // heading step of the search (deg)
  int refine_iterations = 8;        // Gauss-Newton steps after the search
  int min_returns = 40;             // fewer in-band returns: no match (the prediction stands)
  double max_range_m = 10.0;        // returns beyond are not used (the mapper's range) (m)
  // A match whose score (mean probability, 0..1) is below this is refused.
  double min_score = 0.55;
  // The prior toward the prediction (see above): w_t = prior_weight /
  // position_sigma_m and w_r = prior_weight / heading_sigma_rad, the
  // sigmas being how far the odometry may have drifted since the last match
  // (Odometry::*_sigma; floored at half a cell and a quarter degree), so a
  // deviation of one sigma costs prior_weight^2. 0: the map alone.
  double prior_weight = 0.1;
  double position_sigma_m = 0.05;
  double heading_sigma_rad = 0.01;
};

struct ScanMatch {
  bool ok = false;
  Pose2 pose;          // the matched sensor pose (the prediction when !ok)
  double score = 0.0;  // mean occupancy probability at the returns
  int returns = 0;     // returns used
};

// `fine`, if given, is a finer map of the same scans (the matcher's own):
// the search runs on `map`, the refinement on `fine`.
ScanMatch match_scan(const OccupancyGrid& map, const Scan& scan, const Pose2& prediction,
                     const ScanMatcherOptions& options, const OccupancyGrid* fine = nullptr);

}  // namespace hphs
