// A growing log-odds occupancy grid on a fixed global lattice.
//
// Cell (gx, gy) covers [gx * res, (gx + 1) * res) x [gy * res, (gy + 1) * res)
// in world metres; the grid stores a window of that lattice and widens it as
// the robot explores (nothing sizes it from ground truth). Planners read it
// through state(); the lattice lets ground truth and map compare cell by cell.
#pragma once

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <vector>

#include "sim/core/geometry.h"

namespace hphs {

enum class CellState : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex& o) const { return x == o.x && y == o.y; }
  bool operator!=(const CellIndex& o) const { return !(*this == o); }
};

// A 64-bit key of a cell for hash sets and maps (no signed shifts).
inline uint64_t cell_key(CellIndex c) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(c.x)) << 32) | static_cast<uint32_t>(c.y);
}

// A cell whose free / occupied / unknown class changed in a map update.
struct CellChange {
  CellIndex cell;
  CellState before = CellState::kUnknown;
  CellState after = CellState::kUnknown;
};

class OccupancyGrid {
 public:
  // Thresholds are probabilities: above occupied_prob occupied, below
  // free_prob free, unknown between.
  explicit OccupancyGrid(double resolution_m = 0.1, double free_prob = 0.35,
                         double occupied_prob = 0.65);

  double resolution() const { return resolution_; }
  int origin_x() const { return origin_x_; }  // global index of the first column
  int origin_y() const { return origin_y_; }
  int width() const { return width_; }
  int height() const { return height_; }

  CellIndex cell_of(Vec2 p) const {
    return {static_cast<int>(std::floor(p.x / resolution_)),
            static_cast<int>(std::floor(p.y / resolution_))};
  }
  Vec2 center_of(CellIndex c) const {
    return {(c.x + 0.5) * resolution_, (c.y + 0.5) * resolution_};
  }
  bool contains(CellIndex c) const {
    return c.x >= origin_x_ && c.y >= origin_y_ && c.x < origin_x_ + width_ &&
           c.y < origin_y_ + height_;
  }
  // Row-major index into the stored window; c must be contained.
  int index(CellIndex c) const { return (c.y - origin_y_) * width_ + (c.x - origin_x_); }
  CellIndex cell_at(int index) const {
    return {origin_x_ + index % width_, origin_y_ + index / width_};
  }

  float log_odds(CellIndex c) const { return contains(c) ? data_[index(c)] : 0.0f; }
  CellState state(CellIndex c) const { return contains(c) ? classify(data_[index(c)]) : CellState::kUnknown; }
  CellState state_at(int index) const { return classify(data_[index]); }
  CellState classify(float lo) const {
    return lo > occupied_lo_ ? CellState::kOccupied
                             : (lo < free_lo_ ? CellState::kFree : CellState::kUnknown);
  }

  // Widens the window to contain [lo, hi] (global cells), with `pad` cells
  // of margin on a side that grows, so growth happens in few large steps.
  void ensure_contains(CellIndex lo, CellIndex hi, int pad = 64);

  // The classes of n cells from `index` on, as CellState values, into out
  // (branch-free, for passes over many cells).
  void classify_span(int index, int n, uint8_t* out) const {
    // Locals and unaliased pointers: a byte store may alias anything, and
    // the thresholds would be reloaded every cell, the loop not vectorised.
    const float* __restrict__ v = data_.data() + index;
    uint8_t* __restrict__ o = out;
    const float occupied_lo = occupied_lo_, free_lo = free_lo_;
    for (int k = 0; k < n; ++k) {
      const uint8_t occupied = v[k] > occupied_lo, free = v[k] < free_lo;
      o[k] = static_cast<uint8_t>(2 * occupied + free);
    }
    static_assert(static_cast<int>(CellState::kUnknown) == 0 && static_cast<int>(CellState::kFree) == 1 &&
                  static_cast<int>(CellState::kOccupied) == 2);
  }

  float* data() { return data_.data(); }
  const std::vector<float>& data_vector() const { return data_; }

  // Bounding box (global cells, inclusive) of the known cells; false if none.
  bool known_bounds(CellIndex* lo, CellIndex* hi) const;

  // Counts bumped every time the window grows: planners caching per-cell
  // data use it to know their cache is stale.
  int generation() const { return generation_; }

 private:
  double resolution_;
  float free_lo_, occupied_lo_;
  int origin_x_ = 0, origin_y_ = 0, width_ = 0, height_ = 0;
  int generation_ = 0;
  std::vector<float> data_;
};

// Walks the cells of the Bresenham line from `from` to `to`, both included,
// calling visit(CellIndex); stops early when visit returns false. Shared by
// the mapper's ray tracing and the planners' line-of-sight tests.
template <typename Visit>
void walk_line(CellIndex from, CellIndex to, Visit&& visit) {
  int x = from.x, y = from.y;
  const int dx = std::abs(to.x - x), dy = -std::abs(to.y - y);
  const int sx = x < to.x ? 1 : -1, sy = y < to.y ? 1 : -1;
  int err = dx + dy;
  while (visit(CellIndex{x, y})) {
    if (x == to.x && y == to.y) return;
    int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
}

// Converts a probability to log-odds.
inline float prob_to_log_odds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace hphs
