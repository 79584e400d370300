#include "sim/mapping/mapper.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace hphs {

Mapper::Mapper(const MapperOptions& options)
    : options_(options),
      grid_(options.resolution_m, options.free_prob, options.occupied_prob),
      hit_(prob_to_log_odds(options.hit_prob)),
      miss_(prob_to_log_odds(options.miss_prob)),
      min_(prob_to_log_odds(options.min_prob)),
      max_(prob_to_log_odds(options.max_prob)) {}

// Lays the per-cell hit heights out for the grid's current window, keeping
// what was known.
void Mapper::remap_heights() {
  const int w = grid_.width(), h = grid_.height();
  std::vector<float> lo(static_cast<size_t>(w) * h, std::numeric_limits<float>::infinity());
  std::vector<float> hi(lo.size(), -std::numeric_limits<float>::infinity());
  for (int y = 0; y < hz_h_; ++y) {
    for (int x = 0; x < hz_w_; ++x) {
      const size_t i = static_cast<size_t>(y) * hz_w_ + x;
      if (!(hit_lo_[i] <= hit_hi_[i])) continue;
      const int j = grid_.index({hz_ox_ + x, hz_oy_ + y});
      lo[j] = hit_lo_[i];
      hi[j] = hit_hi_[i];
    }
  }
  hit_lo_.swap(lo);
  hit_hi_.swap(hi);
  hz_ox_ = grid_.origin_x();
  hz_oy_ = grid_.origin_y();
  hz_w_ = w;
  hz_h_ = h;
}

void Mapper::mark_obstacle(Vec2 p, float z_lo, float z_hi) {
  marks_.push_back({grid_.cell_of(p), z_lo, z_hi});
}

// A beam without a return is not always open space. Where its column shows
// a surface the beam must have met, it ends there (traced free up to it,
// and no farther):
//  - the channels just below and just above it returned from the same
//    surface (planar distances within a cell): the beam ran between them
//    into it, and its return was lost (read nearer than the minimum range
//    through noise, or dropped);
//  - the column's nearest surface (`nearest`, planar), whatever its height,
//    lies within a cell of the minimum range along this beam: the beam may
//    have met it and read nearer than the minimum, or met it unseen.
// Both happen beside a robot whose LiDAR cannot see its first 0.4 m (a
// Jackal's VLP-16 in a corridor 0.85 m wide). Traced on to the mapping
// range, such beams cleared the cells behind the wall, and every planner
// chased frontiers outside the world.
bool Mapper::near_min_range(const Scan& scan, int c, double planar) const {
  return scan.min_range_m > 0 && planar < scan.min_range_m * chan_[c].cos_e + options_.resolution_m;
}

double Mapper::lost_beam_end(const Scan& scan, int k, int c, double nearest) const {
  const double res = options_.resolution_m;
  double end = options_.mapping_range_m;
  if (near_min_range(scan, c, nearest)) end = std::min(end, nearest);
  int below = c - 1, above = c + 1;
  while (below >= 0 && scan.range(below, k) == Scan::kNoReturn) --below;
  while (above < scan.channels() && scan.range(above, k) == Scan::kNoReturn) ++above;
  if (below >= 0 && above < scan.channels()) {
    const double pb = scan.range(below, k) * chan_[below].cos_e;
    const double pa = scan.range(above, k) * chan_[above].cos_e;
    if (std::abs(pb - pa) <= res) end = std::min(end, std::min(pb, pa));
  }
  return end;
}

void Mapper::insert(const Scan& scan) {
  const int nk = scan.columns();
  const int nc = scan.channels();
  const Vec2 o = scan.pose.position();
  const double range = options_.mapping_range_m;
  const double res = options_.resolution_m;
  const double h0 = scan.mount_height_m;
  const double bmin = scan.band_min_m, bmax = scan.band_max_m;
  const CellIndex c0 = grid_.cell_of(o);

  // Per beam: its in-band planar interval up to its return (or the range),
  // and its hit if the return lies in the band. Endpoints first, so the
  // window can grow once for the whole scan.
  hits_.clear();
  segs_.resize(static_cast<size_t>(nk) * nc);
  seg_end_.assign(nk, -1.0f);
  // Each channel's slope and each column's direction, once per scan: both
  // loops below use them for every beam. A sensor with a beam that meets
  // the floor within its range returns something in every column; an
  // empty column of such a sensor is a fault (see the header).
  chan_.resize(nc);
  bool sees_floor = false;
  for (int c = 0; c < nc; ++c) {
    const double e = scan.elevation_rad[c];
    chan_[c] = {std::tan(e), std::cos(e), std::sin(e)};
    if (e < 0 && h0 > 0 && h0 <= -std::sin(e) * scan.max_range_m) sees_floor = true;
  }
  blind_.assign(nk, sees_floor ? 1 : 0);
  dir_.resize(nk);
  for (int k = 0; k < nk; ++k) {
    const double a = scan.pose.yaw + scan.azimuth_rad[k];
    dir_[k] = {std::cos(a), std::sin(a)};
  }
  CellIndex lo = c0, hi = c0;
  auto widen = [&](CellIndex e) {
    lo = {std::min(lo.x, e.x), std::min(lo.y, e.y)};
    hi = {std::max(hi.x, e.x), std::max(hi.y, e.y)};
  };
  for (const Mark& m : marks_) widen(m.cell);
  for (int k = 0; k < nk; ++k) {
    const double ca = dir_[k].x, sa = dir_[k].y;
    // The part of beam c's planar interval [0, end] where its height
    // z(d) = h0 + d t lies in [bmin, bmax].
    auto band_segment = [&](int c, double end) {
      const double t = chan_[c].tan_e;
      double d0 = 0.0, d1 = end;
      if (t > 0) {
        d0 = std::max(d0, (bmin - h0) / t);
        d1 = std::min(d1, (bmax - h0) / t);
      } else if (t < 0) {
        d0 = std::max(d0, (bmax - h0) / t);
        d1 = std::min(d1, (bmin - h0) / t);
      } else if (h0 < bmin || h0 > bmax) {
        d1 = -1.0;
      }
      Segment& sg = segs_[static_cast<size_t>(k) * nc + c];
      sg = {static_cast<float>(d0), static_cast<float>(d1), static_cast<float>(t)};
      if (d1 > d0 && d1 > seg_end_[k]) seg_end_[k] = static_cast<float>(d1);
    };
    // The beams that returned first: after them the column's nearest
    // surface is known, and a beam without a return that the column
    // explains ends there (lost_beam_end); the others end at the range.
    double nearest = std::numeric_limits<double>::infinity();
    lost_.clear();
    for (int c = 0; c < nc; ++c) {
      const float r = scan.range(c, k);
      if (r == Scan::kNoReturn) {
        lost_.push_back(c);
        continue;
      }
      blind_[k] = 0;
      const double planar = r * chan_[c].cos_e;
      nearest = std::min(nearest, planar);
      const double z = h0 + r * chan_[c].sin_e;
      double end = range;
      if (planar <= range) {
        end = planar;
        if (z >= bmin && z <= bmax) {
          end = planar + 0.5 * res;  // the hit lands half a cell behind the surface
          CellIndex hc = grid_.cell_of({o.x + end * ca, o.y + end * sa});
          hits_.push_back({hc, static_cast<float>(z)});
          widen(hc);
        }
      }
      band_segment(c, end);
    }
    const bool returned = lost_.size() < static_cast<size_t>(nc);
    for (int c : lost_) band_segment(c, returned ? lost_beam_end(scan, k, c, nearest) : range);
    if (seg_end_[k] > 0) widen(grid_.cell_of({o.x + seg_end_[k] * ca, o.y + seg_end_[k] * sa}));
  }
  // The window keeps a margin of unknown cells around everything a scan
  // can touch. Without it a free cell could land in the window's last row
  // or column, with its unknown neighbour outside the window: no planner
  // sees a frontier there (frontier detection looks at cells inside the
  // window), and a robot with a short range declared its start room done
  // with the open door in plain view.
  constexpr int kUnknownMargin = 2;
  grid_.ensure_contains({lo.x - kUnknownMargin, lo.y - kUnknownMargin},
                        {hi.x + kUnknownMargin, hi.y + kUnknownMargin});
  last_lo_ = lo;
  last_hi_ = hi;
  if (stamp_generation_ != grid_.generation()) {
    stamp_.assign(static_cast<size_t>(grid_.width()) * grid_.height(), 0);
    stamp_generation_ = grid_.generation();
    scan_id_ = 0;
    remap_heights();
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
  for (const Hit& h : hits_) {
    const int i = grid_.index(h.cell);
    hit_lo_[i] = std::min(hit_lo_[i], h.z);
    hit_hi_[i] = std::max(hit_hi_[i], h.z);
    if (stamp_[i] == hit_stamp) continue;
    stamp_[i] = hit_stamp;
    update(h.cell, i, std::min(max_, data[i] + hit_));
  }
  // A felt obstacle is certain: the cell goes to the clamp, whatever the
  // beams said before.
  for (const Mark& m : marks_) {
    const int i = grid_.index(m.cell);
    hit_lo_[i] = std::min(hit_lo_[i], m.z_lo);
    hit_hi_[i] = std::max(hit_hi_[i], m.z_hi);
    stamp_[i] = hit_stamp;
    update(m.cell, i, max_);
  }
  marks_.clear();
  // Bresenham from the sensor cell to the farthest in-band end of each
  // column; a cell gets a miss if some channel's in-band interval covers it
  // and, if the cell was ever hit, that channel crossed it at the heights of
  // those hits (a beam over or under an obstacle says nothing about it).
  const double half = 0.5 * res;
  const double height_tol = 0.02;  // m, beyond the beam's rise across a cell
  stopped_.resize(nc);
  for (int k = 0; k < nk; ++k) {
    if (seg_end_[k] <= 0) continue;
    const double ca = dir_[k].x, sa = dir_[k].y;
    const double far = seg_end_[k];
    const CellIndex end = grid_.cell_of({o.x + far * ca, o.y + far * sa});
    const Segment* sg = &segs_[static_cast<size_t>(k) * nc];
    const bool blind = blind_[k] != 0;
    if (blind) std::fill(stopped_.begin(), stopped_.end(), 0);
    // Channel ch is in band at d and, for a cell ever hit, crosses it at
    // the heights of those hits.
    auto crosses = [&](int ch, double d, int i, bool ever_hit) {
      if (!(sg[ch].hi > sg[ch].lo) || d < sg[ch].lo - half || d > sg[ch].hi + half) return false;
      if (!ever_hit) return true;
      const double z = h0 + d * sg[ch].tan_elev;
      const double spread = 0.75 * res * std::abs(sg[ch].tan_elev) + height_tol;
      return z + spread >= hit_lo_[i] && z - spread <= hit_hi_[i];
    };
    auto distance_to = [&](CellIndex c) { return ((c.x + 0.5) * res - o.x) * ca + ((c.y + 0.5) * res - o.y) * sa; };
    // A cell never hit is cleared where some channel's in-band interval
    // covers it. When every interval starts at the same distance (a sensor
    // mounted inside the band: all start at the sensor), their union is one
    // interval, which answers that without a pass over the channels.
    bool one_interval = !blind;
    double union_lo = 0.0, union_hi = -1.0;
    bool any = false;
    for (int ch = 0; ch < nc && one_interval; ++ch) {
      if (!(sg[ch].hi > sg[ch].lo)) continue;
      if (!any) {
        union_lo = sg[ch].lo - half;
        union_hi = sg[ch].hi + half;
        any = true;
      } else if (sg[ch].lo - half != union_lo) {
        one_interval = false;
      } else {
        union_hi = std::max(union_hi, sg[ch].hi + half);
      }
    }
    walk_line(c0, end, [&](CellIndex c) {
      const int i = grid_.index(c);
      // In a column without a return, a beam ends at a surface the map
      // holds at its height, without clearing it.
      // Within a cell of the minimum range, a surface the map holds at any
      // height may be what kept the whole column silent: the beam ends
      // there too.
      if (blind && grid_.classify(data[i]) == CellState::kOccupied) {
        const double d = distance_to(c);
        const bool ever_hit = hit_lo_[i] <= hit_hi_[i];
        for (int ch = 0; ch < nc; ++ch) {
          if (!stopped_[ch] && (near_min_range(scan, ch, d) || (ever_hit && crosses(ch, d, i, true))))
            stopped_[ch] = 1;
        }
      }
      if (stamp_[i] >= miss_stamp) return true;  // missed or hit already this scan
      const double d = distance_to(c);
      const bool ever_hit = hit_lo_[i] <= hit_hi_[i];
      bool clear = false;
      if (!ever_hit && one_interval) {
        clear = d >= union_lo && d <= union_hi;
      } else {
        for (int ch = 0; ch < nc && !clear; ++ch) {
          if (blind && stopped_[ch]) continue;
          clear = crosses(ch, d, i, ever_hit);
        }
      }
      if (clear) {
        stamp_[i] = miss_stamp;
        update(c, i, std::max(min_, data[i] + miss_));
      }
      return true;
    });
  }
}

}  // namespace hphs
