// What a LiDAR is (its options) and what one revolution of it gives (Scan):
// the data the simulated sensor produces and the mapper, the scan matcher
// and the planners read. No simulation behind it.
#pragma once

#include <vector>

#include "sim/core/geometry.h"

namespace hphs {

struct LidarOptions {
  int channels = 16;
  double min_elevation_deg = -15.0;
  double max_elevation_deg = 15.0;
  double mount_height_m = 0.75;  // sensor above the floor
  int columns = 360;             // per revolution
  double rate_hz = 10.0;
  double min_range_m = 0.1;
  double max_range_m = 30.0;
  double noise_sigma_m = 0.008;  // Gaussian range noise
  // The slice that mapper and planners use: per column the nearest return
  // whose height lies in this band (the paper's "specific height z").
  double band_min_m = 0.1;
  double band_max_m = 0.8;
  // One channel: a 2-D LiDAR (LDS-01, RPLIDAR, Hokuyo) scanning the plane at
  // mount_height_m; its single elevation is min_elevation_deg (== max).
  bool planar() const { return channels == 1; }
};

// One revolution. Ranges are along the beam (3-D), in metres; kNoReturn
// marks a beam that met nothing between min_range_m and max_range_m.
struct Scan {
  static constexpr float kNoReturn = -1.0f;
  Pose2 pose;     // sensor pose in the world at the time of the scan
  double mount_height_m = 0.75;
  double max_range_m = 30.0;
  // A surface nearer than this (along the beam) returns nothing: the beam
  // reads as kNoReturn. 0: the producer does not say.
  double min_range_m = 0.0;
  double band_min_m = 0.1;  // the mapping band the LiDAR was set to
  double band_max_m = 0.8;
  std::vector<float> elevation_rad;  // per channel
  std::vector<float> azimuth_rad;    // per column, relative to the heading, in [-pi, pi)
  std::vector<float> range_m;        // [channel * columns + column]
  // Per column: planar distance of the nearest in-band return, or kNoReturn.
  std::vector<float> band_range_m;

  int channels() const { return static_cast<int>(elevation_rad.size()); }
  int columns() const { return static_cast<int>(azimuth_rad.size()); }
  float range(int channel, int column) const { return range_m[channel * columns() + column]; }
};

}  // namespace hphs
