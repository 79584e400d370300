#include "sim/mapper.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace hphs {

Mapper::Mapper(const MapperOptions& options)
    : options_(options),
      grid_(options.resolution_m, options.free_prob, options.occupied_prob),
      hit_(prob_to_log_odds(options.hit_prob)),
      miss_(prob_to_log_odds(options.miss_prob)),
      min_(prob_to_log_odds(options.min_prob)),
      max_(prob_to_log_odds(options.max_prob)) {}

void Mapper::insert(const Scan& scan) {
  const int nk = scan.columns();
  const Vec2 o = scan.pose.position();
  const double range = options_.mapping_range_m;
  const CellIndex c0 = grid_.cell_of(o);

  // Endpoints first, so the window can grow once for the whole scan.
  ends_.resize(nk);
  end_hit_.resize(nk);
  CellIndex lo = c0, hi = c0;
  for (int k = 0; k < nk; ++k) {
    double a = scan.pose.yaw + scan.azimuth_rad[k];
    float r = scan.band_range_m[k];
    bool hit = r != Scan::kNoReturn && r <= range;
    double d = hit ? r + 0.5 * options_.resolution_m : range;
    CellIndex e = grid_.cell_of({o.x + d * std::cos(a), o.y + d * std::sin(a)});
    ends_[k] = e;
    end_hit_[k] = hit ? 1 : 0;
    lo = {std::min(lo.x, e.x), std::min(lo.y, e.y)};
    hi = {std::max(hi.x, e.x), std::max(hi.y, e.y)};
  }
  grid_.ensure_contains(lo, hi);
  last_lo_ = lo;
  last_hi_ = hi;
  if (stamp_generation_ != grid_.generation()) {
    stamp_.assign(static_cast<size_t>(grid_.width()) * grid_.height(), 0);
    stamp_generation_ = grid_.generation();
    scan_id_ = 0;
  }
  ++scan_id_;
  const uint32_t miss_stamp = 2 * scan_id_;
  const uint32_t hit_stamp = 2 * scan_id_ + 1;
  float* data = grid_.data();

  changes_.clear();
  auto update = [&](CellIndex c, int i, float value) {
    CellState before = grid_.classify(data[i]);
    data[i] = value;
    CellState after = grid_.classify(value);
    if (before != after) changes_.push_back({c, before, after});
  };
  for (int k = 0; k < nk; ++k) {
    if (!end_hit_[k]) continue;
    int i = grid_.index(ends_[k]);
    if (stamp_[i] == hit_stamp) continue;
    stamp_[i] = hit_stamp;
    update(ends_[k], i, std::min(max_, data[i] + hit_));
  }
  auto miss = [&](CellIndex c) {
    int i = grid_.index(c);
    if (stamp_[i] < miss_stamp) {
      stamp_[i] = miss_stamp;
      update(c, i, std::max(min_, data[i] + miss_));
    }
  };
  // Bresenham from the sensor cell to each endpoint; a return's cell keeps
  // its hit, a column without one is free up to its end.
  for (int k = 0; k < nk; ++k) {
    const CellIndex end = ends_[k];
    const bool hit = end_hit_[k] != 0;
    walk_line(c0, end, [&](CellIndex c) {
      if (hit && c == end) return false;  // the return's cell keeps its hit
      miss(c);
      return true;
    });
  }
}

}  // namespace hphs
