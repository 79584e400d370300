#include "sim/truth/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hphs {

namespace {

void set_bounds(const World& world, double res, CellIndex* lo, int* w, int* h) {
  Box2 b = world.bounds();
  const double margin = 1.0;
  *lo = {static_cast<int>(std::floor((b.min_x - margin) / res)), static_cast<int>(std::floor((b.min_y - margin) / res))};
  CellIndex hi{static_cast<int>(std::floor((b.max_x + margin) / res)),
               static_cast<int>(std::floor((b.max_y + margin) / res))};
  *w = hi.x - lo->x + 1;
  *h = hi.y - lo->y + 1;
}

}  // namespace

void GroundTruth::rasterise(const World& world, double lo_m, double hi_m, double within_m,
                            std::vector<uint8_t>* out) const {
  const double res = resolution_;
  out->assign(static_cast<size_t>(width_) * height_, 0);
  // Marks the cells whose centre lies within `within_m` of the footprint.
  auto mark = [&](const Primitive& p) {
    Box2 pb = p.bounds();
    int x0 = std::max(static_cast<int>(std::floor((pb.min_x - within_m) / res)) - lo_.x, 0);
    int y0 = std::max(static_cast<int>(std::floor((pb.min_y - within_m) / res)) - lo_.y, 0);
    int x1 = std::min(static_cast<int>(std::floor((pb.max_x + within_m) / res)) - lo_.x, width_ - 1);
    int y1 = std::min(static_cast<int>(std::floor((pb.max_y + within_m) / res)) - lo_.y, height_ - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        Vec2 c{(lo_.x + x + 0.5) * res, (lo_.y + y + 0.5) * res};
        if (p.distance_to(c) <= within_m) (*out)[static_cast<size_t>(y) * width_ + x] = 1;
      }
    }
  };
  for (const Primitive& p : world.primitives) {
    if (!p.overlaps_height(lo_m, hi_m)) continue;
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
}

GroundTruth::GroundTruth(const World& world, double res, double band_lo, double band_hi) : resolution_(res) {
  set_bounds(world, res, &lo_, &width_, &height_);
  rasterise(world, band_lo, band_hi, 0.5 * res, &occ_);
  flood_free(world);
  region_mask_ = free_mask_;
  region_ = free_region_;
}

GroundTruth::GroundTruth(const World& world, const GroundTruthOptions& o) : resolution_(o.resolution_m) {
  set_bounds(world, resolution_, &lo_, &width_, &height_);
  rasterise(world, o.band_lo_m, o.band_hi_m, 0.5 * resolution_, &occ_);
  flood_free(world);
  if (o.robot_radius_m <= 0.0) {
    region_mask_ = free_mask_;
    region_ = free_region_;
    return;
  }
  sweep(world, o);
}

void GroundTruth::flood_free(const World& world) {
  const double res = resolution_;
  free_mask_.assign(occ_.size(), 0);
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
    if (!leaks_ && (x == 0 || y == 0 || x == width_ - 1 || y == height_ - 1)) {
      leaks_ = true;
      leak_point_ = {(lo_.x + x + 0.5) * res, (lo_.y + y + 0.5) * res};
    }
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
            if (xx >= 0 && yy >= 0 && xx < width_ && yy < height_ && reached[yy * width_ + xx]) in = true;
          }
        }
      }
      if (in) {
        free_mask_[i] = 1;
        free_region_.push_back({lo_.x + x, lo_.y + y});
      }
    }
  }
}

void GroundTruth::sweep(const World& world, const GroundTruthOptions& o) {
  const double res = resolution_;
  const size_t n = occ_.size();
  // 1. Configuration space: centres farther than the radius from the body's
  // obstacles, 4-connected to the start (the robot stands there).
  std::vector<uint8_t> body;
  rasterise(world, o.body_lo_m, o.body_hi_m, o.robot_radius_m, &body);
  reach_mask_.assign(n, 0);
  CellIndex s{static_cast<int>(std::floor(world.start.x / res)) - lo_.x,
              static_cast<int>(std::floor(world.start.y / res)) - lo_.y};
  std::vector<int> stack;
  const int si = s.y * width_ + s.x;
  if (!body[si]) {
    stack.push_back(si);
    reach_mask_[si] = 1;
  }
  while (!stack.empty()) {
    int i = stack.back();
    stack.pop_back();
    ++reachable_cells_;
    int x = i % width_, y = i / width_;
    const int nx[4] = {x + 1, x - 1, x, x};
    const int ny[4] = {y, y, y + 1, y - 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width_ || ny[k] >= height_) continue;
      int j = ny[k] * width_ + nx[k];
      if (reach_mask_[j] || body[j]) continue;
      reach_mask_[j] = 1;
      stack.push_back(j);
    }
  }

  // 2. Viewpoints: a lattice of reachable cells (and optionally the boundary
  // of the reachable region, where the robot gets closest to gaps and corners).
  const int step = std::max(1, static_cast<int>(std::lround(o.sweep_spacing_m / res)));
  std::vector<int> views;  // those off the lattice
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      int i = y * width_ + x;
      if (!reach_mask_[i]) continue;
      bool lattice = x % step == 0 && y % step == 0;
      bool boundary = false;
      if (o.sweep_boundary && (x % 2 == 0 || y % 2 == 0)) {
        boundary = x == 0 || y == 0 || x == width_ - 1 || y == height_ - 1 || !reach_mask_[i - 1] ||
                   !reach_mask_[i + 1] || !reach_mask_[i - width_] || !reach_mask_[i + width_];
      }
      if (!lattice && (boundary || i == si)) views.push_back(i);
    }
  }
  // Rays by exact cell traversal (Amanatides-Woo) from the cell centre, so no
  // cell along a ray is skipped and none behind a corner is counted. Every
  // viewpoint is a cell centre, so a ray's cells, as offsets from its
  // viewpoint, are the same from every one: each direction is walked once,
  // up to the range, and the walks are merged into a prefix tree of cells
  // (sim/core/ray_tree.h). A viewpoint replays the tree: a node is reached
  // when every cell before it on its rays was free; an occupied cell is
  // marked and its subtree skipped, as each ray through it stops there. The
  // lattice's viewpoints replay it 64 at a time (replay_lattice), the few
  // others one by one. Either way the cells marked are those the rays mark
  // one by one (this sweep was a sixth of a maze run; it is now a thirtieth).
  const double range = o.mapping_range_m / res;
  const int rays = std::max(8, o.sweep_rays);
  // The truth laid out with a border wider than the range, one byte a cell:
  // the border stops a ray as an occupied cell does, so the replay needs no
  // bounds test (what it marks there is never read), and the seen bit lives
  // beside the occupancy it is read with.
  constexpr uint8_t kOcc = 1, kSeen = 2;
  const int pad = static_cast<int>(std::ceil(range)) + 2;
  const int pw = width_ + 2 * pad;
  std::vector<uint8_t> cells(static_cast<size_t>(pw) * (height_ + 2 * pad), kOcc);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) cells[static_cast<size_t>(y + pad) * pw + x + pad] = occ_[y * width_ + x] ? kOcc : 0;
  }
  std::vector<std::vector<CellIndex>> ray_cells(rays);
  for (int k = 0; k < rays; ++k) {
    const double dx = std::cos(2.0 * M_PI * (k + 0.5) / rays), dy = std::sin(2.0 * M_PI * (k + 0.5) / rays);
    int x = 0, y = 0;
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const double tdx = std::abs(1.0 / dx), tdy = std::abs(1.0 / dy);
    double tx = 0.5 * tdx, ty = 0.5 * tdy;  // from the centre to the first x / y boundary
    for (;;) {
      double t;
      if (tx < ty) {
        t = tx;
        tx += tdx;
        x += sx;
      } else {
        t = ty;
        ty += tdy;
        y += sy;
      }
      if (t > range) break;
      ray_cells[k].push_back({x, y});
    }
  }
  const std::vector<RayTreeNode> ray_tree = build_ray_tree(ray_cells);
  struct Node {
    int offset, skip;  // the cell as an offset in `cells`
  };
  std::vector<Node> tree;
  tree.reserve(ray_tree.size());
  for (const RayTreeNode& r : ray_tree) tree.push_back({r.offset.y * pw + r.offset.x, r.skip});
  uint8_t* const g = cells.data();
  const Node* const t = tree.data();
  const int nodes = static_cast<int>(tree.size());
  // The viewpoints off the lattice (the start, the boundary's), one by one.
  for (int v : views) {
    uint8_t* const base = g + static_cast<size_t>(v / width_ + pad) * pw + v % width_ + pad;
    *base |= kSeen;
    for (int q = 0; q < nodes;) {
      uint8_t* const c = base + t[q].offset;
      const uint8_t here = *c;
      *c = here | kSeen;
      q = (here & kOcc) ? t[q].skip : q + 1;
    }
  }
  std::vector<uint8_t> seen(n, 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) seen[y * width_ + x] = (cells[static_cast<size_t>(y + pad) * pw + x + pad] & kSeen) != 0;
  }
  // The lattice's viewpoints, 64 at a time.
  replay_lattice(ray_tree, step, pad, &seen);

  // 3. Seen cells, plus occupied cells bordering seen free cells.
  region_mask_.assign(n, 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const int i = y * width_ + x;
      bool in = seen[i] != 0;
      if (!in && occ_[i]) {
        for (int dy = -1; dy <= 1 && !in; ++dy) {
          for (int dx = -1; dx <= 1 && !in; ++dx) {
            int xx = x + dx, yy = y + dy;
            if (xx >= 0 && yy >= 0 && xx < width_ && yy < height_) {
              const int j = yy * width_ + xx;
              in = seen[j] && !occ_[j];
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

// Bit-parallel over viewpoints: the lattice's viewpoints of one row are
// `step` cells apart, so for a tree node at (dx, dy) the cells they reach
// all lie in one row and one residue class (x mod step), `step` cells
// apart too. With each row's cells split by residue into bit rows (bit b:
// x = step * (b - pb) + r), 64 viewpoints side by side read and mark their
// 64 cells with one shifted word: a node is reached by the viewpoints
// whose rays were free up to it (a mask per tree depth), marks the cell
// for all of them, and passes on those for which it is free; a subtree
// nobody reaches is skipped. The same cells as one viewpoint at a time.
void GroundTruth::replay_lattice(const std::vector<RayTreeNode>& tree, int step, int pad,
                                 std::vector<uint8_t>* seen) const {
  using Wide = unsigned __int128;
  const int pb = pad / step + 1;  // lattice columns of border on either side
  const int lattice_cols = (width_ + step - 1) / step;
  const int words = (lattice_cols + 2 * pb + 63) / 64 + 2;
  const int rows = height_ + 2 * pad;
  auto row_of = [&](int r, int y_padded) { return (static_cast<std::ptrdiff_t>(r) * rows + y_padded) * words; };
  std::vector<uint64_t> free_bits(static_cast<size_t>(step) * rows * words, 0);
  std::vector<uint64_t> seen_bits(free_bits.size(), 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (occ_[y * width_ + x]) continue;
      const int b = x / step + pb;
      free_bits[row_of(x % step, y + pad) + (b >> 6)] |= uint64_t{1} << (b & 63);
    }
  }
  struct Node {
    std::ptrdiff_t row;  // the node's bit row from its viewpoints' (residue 0, their row)
    int shift;      // its bit from its viewpoint's: dx = step * shift + residue
    int depth, skip;
  };
  std::vector<Node> nodes;
  nodes.reserve(tree.size());
  int max_depth = 0;
  for (const RayTreeNode& t : tree) {
    const int dx = t.offset.x, dy = t.offset.y;
    const int r = ((dx % step) + step) % step;
    nodes.push_back({(static_cast<std::ptrdiff_t>(r) * rows + dy) * words, (dx - r) / step, t.depth, t.skip});
    max_depth = std::max(max_depth, t.depth);
  }
  std::vector<uint64_t> masks(max_depth + 2, 0);
  const int chunks = (lattice_cols + 63) / 64;
  const int n = static_cast<int>(nodes.size());
  for (int vy = 0; vy < height_; vy += step) {
    const std::ptrdiff_t base = row_of(0, vy + pad);
    for (int c = 0; c < chunks; ++c) {
      uint64_t root = 0;
      for (int t = 0; t < 64; ++t) {
        const int x = step * (64 * c + t);
        if (x < width_ && reach_mask_[vy * width_ + x]) root |= uint64_t{1} << t;
      }
      if (root == 0) continue;
      auto mark = [&](std::ptrdiff_t row, int pos, uint64_t m) {
        const Wide v = static_cast<Wide>(m) << (pos & 63);
        uint64_t* w = &seen_bits[row + (pos >> 6)];
        w[0] |= static_cast<uint64_t>(v);
        w[1] |= static_cast<uint64_t>(v >> 64);
      };
      const int pos0 = 64 * c + pb;
      mark(base, pos0, root);
      masks[0] = root;
      for (int q = 0; q < n;) {
        const Node& nd = nodes[q];
        const uint64_t reach = masks[nd.depth];
        const std::ptrdiff_t row = base + nd.row;
        const int pos = pos0 + nd.shift;
        mark(row, pos, reach);
        const uint64_t* f = &free_bits[row + (pos >> 6)];
        const uint64_t free_here = static_cast<uint64_t>(((static_cast<Wide>(f[1]) << 64) | f[0]) >> (pos & 63));
        const uint64_t go_on = reach & free_here;
        if (go_on) {
          masks[nd.depth + 1] = go_on;
          ++q;
        } else {
          q = nd.skip;
        }
      }
    }
  }
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const int b = x / step + pb;
      if ((seen_bits[row_of(x % step, y + pad) + (b >> 6)] >> (b & 63)) & 1) (*seen)[y * width_ + x] = 1;
    }
  }
}

bool GroundTruth::occupied(CellIndex c) const { return mask_at(occ_, c); }

bool GroundTruth::in_region(CellIndex c) const { return mask_at(region_mask_, c); }

int GroundTruth::count_known(const OccupancyGrid& map, const std::vector<CellIndex>& cells) {
  int n = 0;
  for (const CellIndex& c : cells) {
    if (map.contains(c) && map.state_at(map.index(c)) != CellState::kUnknown) ++n;
  }
  return n;
}

MapAccuracy GroundTruth::map_accuracy(const OccupancyGrid& map, double surface_m) const {
  MapAccuracy a;
  const int r = static_cast<int>(std::floor(surface_m / resolution_ + 1e-9));
  const double r2 = (surface_m / resolution_) * (surface_m / resolution_) + 1e-9;
  auto surface = [&](CellIndex c) {
    if (!occupied(c)) return false;
    return !occupied({c.x + 1, c.y}) || !occupied({c.x - 1, c.y}) || !occupied({c.x, c.y + 1}) ||
           !occupied({c.x, c.y - 1});
  };
  int occ_ok = 0, free_ok = 0;
  const int n = map.width() * map.height();
  for (int i = 0; i < n; ++i) {
    const CellState st = map.state_at(i);
    if (st == CellState::kUnknown) continue;
    const CellIndex c = map.cell_at(i);
    if (st == CellState::kFree) {
      ++a.free_cells;
      if (!occupied(c)) ++free_ok;
      continue;
    }
    ++a.occupied_cells;
    bool near = false;
    for (int dy = -r; dy <= r && !near; ++dy) {
      for (int dx = -r; dx <= r && !near; ++dx) {
        if (dx * dx + dy * dy <= r2 && surface({c.x + dx, c.y + dy})) near = true;
      }
    }
    if (near) ++occ_ok;
  }
  if (a.occupied_cells > 0) a.occupied = static_cast<double>(occ_ok) / a.occupied_cells;
  if (a.free_cells > 0) a.free = static_cast<double>(free_ok) / a.free_cells;
  return a;
}

}  // namespace hphs
