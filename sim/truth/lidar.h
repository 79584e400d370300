// A simulated multi-channel spinning LiDAR (VLP-16 / RS-Helios-16P like).
//
// Each column is one planar Box2D ray; the footprints it crosses, with their
// height ranges, decide per channel which surface the inclined beam meets
// first: a side face, a top or bottom face, or the floor (z = 0).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/core/geometry.h"
#include "sim/core/noise.h"
#include "sim/core/scan.h"

namespace hphs {

class Physics;
struct RayHit;

class Lidar {
 public:
  Lidar(const LidarOptions& options, uint64_t seed);

  // Scans the scene from `pose` into *out (its buffers are reused).
  void scan(const Physics& physics, const Pose2& pose, Scan* out);

  const LidarOptions& options() const { return options_; }

 private:
  LidarOptions options_;
  GaussianNoise noise_;
  std::vector<double> tan_elev_, cos_elev_, sin_elev_;
  std::vector<double> world_angles_;
  std::vector<std::vector<RayHit>> hits_;
};

// The planar distance at which a beam leaving height h0 with slope
// tan_elev (dz per planar metre) first meets a surface: a footprint side,
// top or bottom, or the floor; infinity if none within the hits.
double first_surface(double h0, double tan_elev, const std::vector<RayHit>& hits);

}  // namespace hphs
