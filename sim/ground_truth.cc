#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>

namespace hphs {

GroundTruth::GroundTruth(const World& world, double res, double band_lo, double band_hi)
    : resolution_(res) {
  Box2 b = world.bounds();
  const double margin = 1.0;
  lo_ = {static_cast<int>(std::floor((b.min_x - margin) / res)),
         static_cast<int>(std::floor((b.min_y - margin) / res))};
  CellIndex hi{static_cast<int>(std::floor((b.max_x + margin) / res)),
               static_cast<int>(std::floor((b.max_y + margin) / res))};
  width_ = hi.x - lo_.x + 1;
  height_ = hi.y - lo_.y + 1;
  occ_.assign(static_cast<size_t>(width_) * height_, 0);
  region_mask_.assign(occ_.size(), 0);

  const double half = 0.5 * res;
  // Marks the cells whose centre lies within half a cell of the footprint.
  auto mark = [&](const Primitive& p) {
    Box2 pb = p.bounds();
    int x0 = std::max(static_cast<int>(std::floor((pb.min_x - half) / res)) - lo_.x, 0);
    int y0 = std::max(static_cast<int>(std::floor((pb.min_y - half) / res)) - lo_.y, 0);
    int x1 = std::min(static_cast<int>(std::floor((pb.max_x + half) / res)) - lo_.x, width_ - 1);
    int y1 = std::min(static_cast<int>(std::floor((pb.max_y + half) / res)) - lo_.y, height_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        Vec2 c{(lo_.x + x + 0.5) * res, (lo_.y + y + 0.5) * res};
        if (p.distance_to(c) <= half) occ_[static_cast<size_t>(y) * width_ + x] = 1;
      }
    }
  };
  for (const Primitive& p : world.primitives) {
    if (!p.overlaps_height(band_lo, band_hi)) continue;
    if (p.type != PrimitiveType::kChain) {
      mark(p);
      continue;
    }
    // Segment by segment: a chain's bounding box may span the whole map.
    Primitive seg;
    seg.type = PrimitiveType::kChain;
    for (size_t i = 0; i < p.vertices.size(); ++i) {
      seg.vertices = {p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]};
      mark(seg);
    }
  }

  // 4-connected flood fill of the free space from the start.
  CellIndex s{static_cast<int>(std::floor(world.start.x / res)) - lo_.x,
              static_cast<int>(std::floor(world.start.y / res)) - lo_.y};
  std::vector<int> stack;
  std::vector<uint8_t> reached(occ_.size(), 0);
  int si = s.y * width_ + s.x;
  if (!occ_[si]) {
    stack.push_back(si);
    reached[si] = 1;
  }
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    int x = i % width_, y = i / width_;
    if (x == 0 || y == 0 || x == width_ - 1 || y == height_ - 1) leaks_ = true;
    const int nx[4] = {x + 1, x - 1, x, x};
    const int ny[4] = {y, y, y + 1, y - 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width_ || ny[k] >= height_) continue;
      int j = ny[k] * width_ + nx[k];
      if (reached[j] || occ_[j]) continue;
      reached[j] = 1;
      stack.push_back(j);
    }
  }
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      int i = y * width_ + x;
      bool in = reached[i] != 0;
      if (!in && occ_[i]) {
        for (int dy = -1; dy <= 1 && !in; ++dy) {
          for (int dx = -1; dx <= 1 && !in; ++dx) {
            int xx = x + dx, yy = y + dy;
            if (xx >= 0 && yy >= 0 && xx < width_ && yy < height_ && reached[yy * width_ + xx]) {
              in = true;
            }
          }
        }
      }
      if (in) {
        region_mask_[i] = 1;
        region_.push_back({lo_.x + x, lo_.y + y});
      }
    }
  }
}

bool GroundTruth::occupied(CellIndex c) const {
  int x = c.x - lo_.x, y = c.y - lo_.y;
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
  return occ_[static_cast<size_t>(y) * width_ + x] != 0;
}

bool GroundTruth::in_region(CellIndex c) const {
  int x = c.x - lo_.x, y = c.y - lo_.y;
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
  return region_mask_[static_cast<size_t>(y) * width_ + x] != 0;
}

int GroundTruth::known_cells(const OccupancyGrid& map) const {
  int n = 0;
  for (const CellIndex& c : region_) {
    if (map.contains(c) && map.state_at(map.index(c)) != CellState::kUnknown) ++n;
  }
  return n;
}

}  // namespace hphs
