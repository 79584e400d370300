// A simulated multi-channel spinning LiDAR (VLP-16 / RS-Helios-16P like).
//
// Each column is one planar Box2D ray; the footprints it crosses, with their
// height ranges, decide per channel which surface the inclined beam meets
// first: a side face, a top or bottom face, or the floor (z = 0).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/geometry.h"

namespace hphs {

class Physics;
struct RayHit;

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
// marks a beam that met nothing within range.
struct Scan {
  static constexpr float kNoReturn = -1.0f;
  Pose2 pose;     // sensor pose in the world at the time of the scan
  double mount_height_m = 0.75;
  double max_range_m = 30.0;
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

// Gaussian noise: seeded xoshiro256++ (Blackman and Vigna) through a
// 128-layer ziggurat (Marsaglia and Tsang 2000, in Doornik's ZIGNOR form).
// Only integer arithmetic and libm's exp and log, so the sequence is the
// same with every standard library (std::normal_distribution's is not).
// About 99 % of samples take one 64-bit draw, a compare and a multiply: the
// low 7 bits pick the layer, the top 53 the abscissa. (Rejected: the
// Mersenne twister through Marsaglia's polar method, 25 to 29 ns a sample
// with a log and a square root per pair, half of a noisy scan.)
class GaussianNoise {
 public:
  explicit GaussianNoise(uint64_t seed);
  double sample(double sigma) {
    if (sigma <= 0.0) return 0.0;
    const uint64_t b = next();
    const int i = static_cast<int>(b & 127);
    const double u = static_cast<double>(b >> 11) * 0x1.0p-52 - 1.0;  // uniform in [-1, 1)
    if (std::fabs(u) < ratio_[i]) return sigma * u * x_[i];
    return sigma * slow(i, u);
  }
  // The raw 64-bit stream (tests).
  uint64_t next() {
    const uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // Uniform in (0, 1].
  double uniform_open0() { return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53; }
  // The wedges and the tail: the rare samples outside a layer's core.
  double slow(int layer, double u);
  uint64_t s_[4];
  const double* x_;      // layer edges x_[0..128]; x_[0] the base strip's width
  const double* ratio_;  // x_[i + 1] / x_[i]
};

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
