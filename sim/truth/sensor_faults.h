// Sensor faults: what a real LiDAR gets wrong beyond range noise, applied
// to a Scan after Lidar::scan (sim/truth/lidar.h) and before anything reads it.
// Opt-in: with every rate 0 the scan is left as it is, bit for bit.
//
//  - angular noise: each column's azimuth off by N(0, angular_noise_deg),
//    drawn per scan (encoder jitter; the beams still hit where they hit,
//    the robot believes they went elsewhere);
//  - dropped returns: a fraction of columns return nothing on every
//    channel (dark or specular surfaces, rain);
//  - spurious short returns: a fraction of columns report an obstacle at a
//    uniform distance between min_range_m and the true return (or the max
//    range): dust, a passing leg, a cross-talk echo.
// Seeded by the run's seed through its own generator.
#pragma once

#include <cstdint>
#include <random>

#include "sim/core/noise.h"
#include "sim/core/scan.h"

namespace hphs {

struct SensorFaultOptions {
  double angular_noise_deg = 0.0;  // per-column azimuth noise, standard deviation (deg)
  double dropout_fraction = 0.0;   // fraction of columns with no return (0..1)
  double spurious_fraction = 0.0;  // fraction of columns with a false short return (0..1)
  double spurious_min_m = 0.1;     // nearest a false return may be (m)
  bool enabled() const { return angular_noise_deg > 0 || dropout_fraction > 0 || spurious_fraction > 0; }
};

class SensorFaults {
 public:
  SensorFaults(const SensorFaultOptions& options, uint64_t seed);
  // Applies the faults to *scan in place (nothing when !enabled()).
  void apply(Scan* scan);
  const SensorFaultOptions& options() const { return options_; }

 private:
  SensorFaultOptions options_;
  std::mt19937_64 rng_;
  GaussianNoise noise_;
  // Uniform on [0, 1) from the 64-bit generator directly (the standard
  // distributions differ between libraries).
  double uniform();
};

}  // namespace hphs
