// HPHS hybrid frontier sampling (paper, Sec. III-A).
//
// 1) From the LiDAR: the cloud's slice around the sensor height, binned by
//    polar angle, nearest range per bin; a frontier point between two bins
//    whose ranges differ by r_gap (Eq. 1), and one on the middle of every run
//    of empty bins spanning theta_inf (Eq. 2). The cost depends on the scan
//    only, never on the map's size.
// 2) From the map image: edges between known and unknown in a window of
//    radius d_s around the robot (Canny minus grown obstacles, contour
//    centroids), as the published code does.
#pragma once

#include <vector>

#include "sim/core/geometry.h"
#include "sim/core/scan.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

enum class FrontierKind { kGap = 0, kOpenSector = 1, kImage = 2 };

struct FrontierPoint {
  Vec2 p;
  FrontierKind kind = FrontierKind::kGap;
};

struct LidarSamplingOptions {
  double slice_half_height_m = 0.2;  // slice: points within this of the sensor height (published code)
  double min_range_m = 0.2;          // planar range kept (published code)
  double max_range_m = 10.0;         // empty bins count as this range (published code)
  int bins = 360;                    // 1 degree bins over the full circle, wrapping (code: 361 over -180..180)
  double r_gap_m = 1.2;              // Eq. 1: r_gap
  int theta_inf_bins = 15;           // Eq. 2: theta_inf, in bins (15 deg)
  double open_sector_half_fov_deg = 90.0;  // open sectors only in front (published code)
  // Ours: a range jump whose far return lies on the line of the near
  // return's surface (within this, m) is one surface seen at a grazing
  // angle, not an occlusion, and gives no gap frontier. 0 = off (the code).
  double surface_tolerance_m = 0.1;
};

// The binned slice: planar range per bin (max_range_m where empty), bin i
// at relative angle -180 + i * 360 / bins degrees; bin bins - 1 neighbours
// bin 0. Exposed for tests.
std::vector<double> bin_slice(const Scan& scan, const LidarSamplingOptions& o);

// Frontier points in the world frame from the scan (Eq. 1, 2).
std::vector<FrontierPoint> sample_lidar_frontiers(const Scan& scan, const LidarSamplingOptions& o);

// Same on already binned ranges, with the sensor at `pose`.
std::vector<FrontierPoint> sample_binned(const std::vector<double>& ranges, const Pose2& pose,
                                         const LidarSamplingOptions& o);

struct ImageSamplingOptions {
  double window_half_m = 4.0;        // d_s: local window half-size (published code: +-4 m square)
  double global_window_half_m = 50.0;// fallback window when no frontier is left anywhere
  int obstacle_grow_px = 5;          // obstacle contours drawn this thick before subtraction
};

// A box of global cells, inclusive.
struct CellBox {
  CellIndex lo, hi;
};

// Image frontiers of the map within +-half_m of `centre` (Canny edges of the
// known/unknown image minus grown obstacles; one point per contour, the
// centroid, or the mean of its points when its area is zero).
// With `known` (a box outside which every cell is unknown), the image is
// drawn over its part of the window only; the points are the same.
std::vector<FrontierPoint> sample_image_frontiers(const OccupancyGrid& map, Vec2 centre, double half_m,
                                                  const ImageSamplingOptions& o, const CellBox* known = nullptr);

}  // namespace hphs
