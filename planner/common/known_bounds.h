// The bounding box of the map's known cells, kept from the mapper's list
// of changes (a full scan of the map only when its window moved). HPHS
// segments it into subregions, TDLE samples its trees and regions in it.
#pragma once

#include <algorithm>

#include "planner/common/planner.h"

namespace hphs {

class KnownBounds {
 public:
  // Brings the box up to date with the input's map; false while nothing
  // is known.
  bool update(const PlannerInput& in) {
    const OccupancyGrid& map = *in.map;
    if (in.changes == nullptr || generation_ != map.generation()) {
      valid_ = map.known_bounds(&lo_, &hi_);
      generation_ = map.generation();
      return valid_;
    }
    for (const CellChange& c : *in.changes) {
      if (c.after == CellState::kUnknown) continue;
      if (!valid_) {
        lo_ = hi_ = c.cell;
        valid_ = true;
      }
      lo_ = {std::min(lo_.x, c.cell.x), std::min(lo_.y, c.cell.y)};
      hi_ = {std::max(hi_.x, c.cell.x), std::max(hi_.y, c.cell.y)};
    }
    return valid_;
  }
  bool valid() const { return valid_; }  // something is known
  // Global cells, inclusive.
  CellIndex lo() const { return lo_; }
  CellIndex hi() const { return hi_; }
  // The box grown by `rim` cells, in the map's local cells (inclusive),
  // clipped to the window less `inset` cells on each side: where a pass
  // over the known cells and their neighbours needs to look. False when
  // nothing is known or the clipped box is empty.
  bool local_box(const OccupancyGrid& map, int rim, int inset, int* x0, int* y0, int* x1, int* y1) const {
    if (!valid_) return false;
    *x0 = std::max(inset, lo_.x - map.origin_x() - rim);
    *y0 = std::max(inset, lo_.y - map.origin_y() - rim);
    *x1 = std::min(map.width() - 1 - inset, hi_.x - map.origin_x() + rim);
    *y1 = std::min(map.height() - 1 - inset, hi_.y - map.origin_y() + rim);
    return *x0 <= *x1 && *y0 <= *y1;
  }

 private:
  int generation_ = -1;
  bool valid_ = false;
  CellIndex lo_, hi_;
};

}  // namespace hphs
