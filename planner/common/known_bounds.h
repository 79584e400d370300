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

 private:
  int generation_ = -1;
  bool valid_ = false;
  CellIndex lo_, hi_;
};

}  // namespace hphs
