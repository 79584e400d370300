#include "sim/truth/sensor_faults.h"

#include <algorithm>
#include <cmath>

#include "sim/core/geometry.h"

namespace hphs {

SensorFaults::SensorFaults(const SensorFaultOptions& options, uint64_t seed)
    // Streams of their own, apart from the LiDAR's and the odometry's.
    : options_(options), rng_(seed ^ 0xc2b2ae3d27d4eb4full), noise_(seed ^ 0x165667b19e3779f9ull) {}

double SensorFaults::uniform() { return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0); }

void SensorFaults::apply(Scan* scan) {
  if (!options_.enabled()) return;
  const int nk = scan->columns(), nc = scan->channels();
  const double sigma = deg_to_rad(options_.angular_noise_deg);
  for (int k = 0; k < nk; ++k) {
    // Draw all three every column, whatever fires, so one fault's rate
    // does not shift the others' sequences.
    const double u_drop = uniform(), u_spur = uniform(), u_dist = uniform();
    const double da = sigma > 0 ? noise_.sample(sigma) : 0.0;
    if (da != 0.0) scan->azimuth_rad[k] = static_cast<float>(wrap_angle(scan->azimuth_rad[k] + da));
    if (u_drop < options_.dropout_fraction) {
      for (int c = 0; c < nc; ++c) scan->range_m[static_cast<size_t>(c) * nk + k] = Scan::kNoReturn;
      scan->band_range_m[k] = Scan::kNoReturn;
      continue;
    }
    if (u_spur < options_.spurious_fraction) {
      const float br = scan->band_range_m[k];
      const double far = br == Scan::kNoReturn ? scan->max_range_m : br;
      if (far <= options_.spurious_min_m) continue;
      const double d = options_.spurious_min_m + u_dist * (far - options_.spurious_min_m);
      // The same planar distance on every channel: a thin vertical thing
      // (a leg, a dust plume) in front of the surface.
      for (int c = 0; c < nc; ++c) {
        const double ce = std::cos(static_cast<double>(scan->elevation_rad[c]));
        float& r = scan->range_m[static_cast<size_t>(c) * nk + k];
        const double rr = d / std::max(ce, 1e-3);
        if (r == Scan::kNoReturn || rr < r) r = static_cast<float>(rr);
      }
      scan->band_range_m[k] = static_cast<float>(d);
    }
  }
}

}  // namespace hphs
