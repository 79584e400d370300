// Log-odds occupancy mapping from the LiDAR's height band, height-aware: the
// 2-D projection of a voxel map over the band, without the voxels.
//
// Inverse sensor model per beam (channel x column): a return whose height
// lies in the band [scan.band_min_m, band_max_m] within mapping_range_m is a
// hit in its cell; free evidence is added only along the part of a beam that
// runs inside the band (z(d) = mount + d * tan(elevation)), up to its return
// or mapping_range_m (the published implementation caps rays at 10 m). Each
// cell remembers the heights at which it was hit; a beam crossing a cell
// clears it only if it crossed at those heights, so a ray that passed over or
// under an obstacle (a low cart seen from afar, then overflown by every beam
// close by) leaves it occupied, as a voxel projection would (the published
// implementation projects a 3-D voxel map onto its 2-D grid; this keeps the
// 2-D format and only the voxels' verdicts). A cell never hit
// is cleared by any in-band crossing. Within one scan a cell is
// updated once, and a hit wins over a miss; a hit is placed half a cell
// behind the measured surface (inside the obstacle), and hits weigh more
// than misses. Together these keep rays that graze a wall from punching
// holes into it. (Sparing the hit's neighbours from misses as well was
// tried: it left the wall cells in front of the surface unknown for good,
// 0.5 % of completion on indoor 1.)
//
// A 3-D LiDAR whose lower beams meet the floor within range returns
// something in every column; a column in which none of its beams returned
// is a fault (returns dropped by glass, a black surface, the sensor). Such a
// column is traced free to mapping_range_m as before, but each of its beams
// only up to the first cell the map holds occupied at that beam's height: a
// surface the map knows there contradicts the empty column, and a dropped
// column must not clear the far side of a wall it never saw. A beam that
// passed over an obstacle at another height goes on, as above. With perfect
// sensing no such column occurs. A 2-D LiDAR's column is empty wherever
// nothing lies within range, so there a dropped column cannot be told from
// open space, and is traced free to the range (as on a real robot).
//
// A single beam without a return in a column that did return is traced
// free to mapping_range_m (open space, as Cartographer's missing-data
// rays), unless the column shows the surface it met: its neighbouring
// channels below and above returned from one surface, or a surface lies
// within a cell of the sensor's minimum range (Scan::min_range_m) along
// it. Then it ends there. The window keeps two unknown cells around
// everything a scan marks, so a frontier never lies outside it.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/core/scan.h"
#include "sim/core/occupancy_grid.h"

namespace hphs {

struct MapperOptions {
  double resolution_m = 0.1;
  double hit_prob = 0.75;   // inverse sensor model, probability at a return
  double miss_prob = 0.4;   // ... and along the ray before it
  double min_prob = 0.12;   // clamping, so the map can change its mind
  double max_prob = 0.97;
  double free_prob = 0.35;      // below: free
  double occupied_prob = 0.65;  // above: occupied
  double mapping_range_m = 10.0;
};

class Mapper {
 public:
  explicit Mapper(const MapperOptions& options);

  void insert(const Scan& scan);
  // An obstacle felt (a bumper's contact) at p, between the heights z_lo and
  // z_hi: its cell is set occupied (the clamp) with the next scan, so that
  // scan's changes hold it; a beam that passes over or under those heights
  // does not clear it.
  void mark_obstacle(Vec2 p, float z_lo, float z_hi);

  const OccupancyGrid& grid() const { return grid_; }
  const MapperOptions& options() const { return options_; }
  // Bounding box (global cells, inclusive) of the cells the last insert
  // touched; incremental consumers re-evaluate only there.
  CellIndex last_lo() const { return last_lo_; }
  CellIndex last_hi() const { return last_hi_; }
  // The cells whose class changed in the last insert, each once: what
  // incremental consumers (costmap, frontier detection) need to revisit.
  const std::vector<CellChange>& last_changes() const { return changes_; }

 private:
  MapperOptions options_;
  OccupancyGrid grid_;
  float hit_, miss_, min_, max_;
  std::vector<uint32_t> stamp_;  // per cell: 2 * scan id (+1 for a hit)
  uint32_t scan_id_ = 0;
  int stamp_generation_ = -1;
  CellIndex last_lo_, last_hi_;
  std::vector<CellIndex> ends_;
  std::vector<CellChange> changes_;
  // Per cell of the window: the band heights (m) of the hits seen there
  // (lo > hi: never hit), and the window they were laid out for.
  std::vector<float> hit_lo_, hit_hi_;
  int hz_ox_ = 0, hz_oy_ = 0, hz_w_ = 0, hz_h_ = 0;
  struct Hit {
    CellIndex cell;
    float z;
  };
  std::vector<Hit> hits_;
  struct Mark {
    CellIndex cell;
    float z_lo, z_hi;
  };
  std::vector<Mark> marks_;  // felt since the last insert
  struct Segment {
    float lo, hi, tan_elev;
  };
  std::vector<Segment> segs_;      // per column x channel, in-band planar intervals
  std::vector<float> seg_end_;     // per column: the farthest segment end
  std::vector<uint8_t> blind_;     // per column: no beam returned
  std::vector<uint8_t> stopped_;   // per channel, in the column being traced
  std::vector<int> lost_;          // the channels without a return, in the column being read
  struct Channel {
    double tan_e, cos_e, sin_e;
  };
  std::vector<Channel> chan_;      // per channel, this scan's elevation trigonometry
  // Where beam (column k, channel c), which returned nothing, ends: the
  // mapping range, or the surface its column shows it met (see the .cc).
  double lost_beam_end(const Scan& scan, int k, int c, double nearest) const;
  // A surface at this planar distance lies within a cell of the sensor's
  // minimum range along channel c: it may be what kept the beam silent.
  bool near_min_range(const Scan& scan, int c, double planar) const;
  std::vector<Vec2> dir_;          // per column, this scan's world direction (cos, sin)
  void remap_heights();
};

}  // namespace hphs
