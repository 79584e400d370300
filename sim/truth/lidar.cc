#include "sim/truth/lidar.h"

#include <cmath>
#include <limits>

#include "sim/truth/physics.h"

namespace hphs {

double first_surface(double h0, double t, const std::vector<RayHit>& hits) {
  double best = std::numeric_limits<double>::infinity();
  if (t < 0.0) best = h0 / -t;  // the floor
  for (const RayHit& h : hits) {
    if (h.d_in >= best) continue;
    double z_in = h0 + h.d_in * t;
    if (z_in >= h.z_min && z_in <= h.z_max) {
      // The side face; a footprint around the sensor (d_in = 0) with the
      // sensor inside its height range cannot happen for a free robot.
      if (h.d_in > 0.0) best = h.d_in;
    } else if (z_in > h.z_max && t < 0.0) {
      double d = (h.z_max - h0) / t;  // descends onto the top face
      if (d > h.d_in && d <= h.d_out && d < best) best = d;
    } else if (z_in < h.z_min && t > 0.0) {
      double d = (h.z_min - h0) / t;  // rises into the bottom face
      if (d > h.d_in && d <= h.d_out && d < best) best = d;
    }
  }
  return best;
}

Lidar::Lidar(const LidarOptions& options, uint64_t seed) : options_(options), noise_(seed) {
  for (int c = 0; c < options_.channels; ++c) {
    double e = options_.channels == 1
                   ? deg_to_rad(0.5 * (options_.min_elevation_deg + options_.max_elevation_deg))
                   : deg_to_rad(options_.min_elevation_deg +
                                (options_.max_elevation_deg - options_.min_elevation_deg) * c /
                                    (options_.channels - 1));
    tan_elev_.push_back(std::tan(e));
    cos_elev_.push_back(std::cos(e));
    sin_elev_.push_back(std::sin(e));
  }
}

void Lidar::scan(const Physics& physics, const Pose2& pose, Scan* out) {
  const int nc = options_.channels;
  const int nk = options_.columns;
  out->pose = pose;
  out->mount_height_m = options_.mount_height_m;
  out->max_range_m = options_.max_range_m;
  out->min_range_m = options_.min_range_m;
  out->band_min_m = options_.band_min_m;
  out->band_max_m = options_.band_max_m;
  out->elevation_rad.resize(nc);
  for (int c = 0; c < nc; ++c) out->elevation_rad[c] = static_cast<float>(std::atan(tan_elev_[c]));
  out->azimuth_rad.resize(nk);
  out->range_m.assign(static_cast<size_t>(nc) * nk, Scan::kNoReturn);
  out->band_range_m.assign(nk, Scan::kNoReturn);
  world_angles_.resize(nk);
  for (int k = 0; k < nk; ++k) {
    double az = -kPi + 2.0 * kPi * k / nk;
    out->azimuth_rad[k] = static_cast<float>(az);
    world_angles_[k] = pose.yaw + az;
  }
  const double h0 = options_.mount_height_m;
  Physics::BeamFan fan{h0, tan_elev_.front(), tan_elev_.back()};
  physics.cast_fan(pose.position(), world_angles_, options_.max_range_m, &hits_, &fan);
  for (int k = 0; k < nk; ++k) {
    double band = std::numeric_limits<double>::infinity();
    for (int c = 0; c < nc; ++c) {
      double d = first_surface(h0, tan_elev_[c], hits_[k]);
      if (!std::isfinite(d)) continue;
      double r = d / cos_elev_[c];
      if (r > options_.max_range_m) continue;
      r += noise_.sample(options_.noise_sigma_m);
      if (r < options_.min_range_m || r > options_.max_range_m) continue;
      out->range_m[static_cast<size_t>(c) * nk + k] = static_cast<float>(r);
      double z = h0 + r * sin_elev_[c];
      double planar = r * cos_elev_[c];
      if (z >= options_.band_min_m && z <= options_.band_max_m && planar < band) band = planar;
    }
    if (std::isfinite(band)) out->band_range_m[k] = static_cast<float>(band);
  }
}

}  // namespace hphs
