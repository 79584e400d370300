// The incremental structures against a full recompute, cell for cell: over
// random scans on random generated worlds, after every scan, the costmap
// (from the dirty box and from the change list), the dense frontier cells,
// the known bounds and HPHS's path field equal what a fresh object computes
// from the whole map. Poses jump at random (through walls too), so the map's
// window grows in steps and changes arrive in every pattern.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "planner/navigation/costmap.h"
#include "planner/frontier/frontier_planner.h"
#include "planner/hphs/path_field.h"
#include "planner/common/frontier_cells.h"
#include "planner/common/known_bounds.h"
#include "sim/truth/generate.h"
#include "sim/truth/lidar.h"
#include "sim/mapping/mapper.h"
#include "sim/truth/physics.h"

namespace hphs {
namespace {

// A generated world scanned from random poses.
class RandomScans {
 public:
  RandomScans(const std::string& kind, uint64_t seed) : rng_(seed) {
    GenerateOptions g;
    g.kind = kind;
    g.seed = seed;
    g.width_m = 14.0;
    g.height_m = 10.0;
    world_ = generate_world(g);
    physics_ = std::make_unique<Physics>(world_, RobotOptions{}, 0.02);
    LidarOptions lo;
    lo.columns = 180;  // half the default: twice as many scans per second of test
    lidar_ = std::make_unique<Lidar>(lo, seed);
    mapper_ = std::make_unique<Mapper>(MapperOptions{});
  }

  // Scans from a random pose clear of every obstacle and inserts the scan.
  void step() {
    const int generation = map().generation();
    const Box2 b = world_.bounds();
    std::uniform_real_distribution<double> ux(b.min_x, b.max_x), uy(b.min_y, b.max_y), yaw(-kPi, kPi);
    Pose2 pose;
    for (int tries = 0; tries < 1000; ++tries) {
      pose = {ux(rng_), uy(rng_), yaw(rng_)};
      bool clear = true;
      for (const Primitive& p : world_.primitives) clear = clear && p.distance_to(pose.position()) > 0.35;
      if (clear) break;
    }
    lidar_->scan(*physics_, pose, &scan_);
    mapper_->insert(scan_);
    pose_ = pose;
    incremental_steps_ += map().generation() == generation && !mapper_->last_changes().empty();
  }
  // Scans after which the window stayed and cells changed: the incremental
  // paths proper (a grown window recomputes everything).
  int incremental_steps() const { return incremental_steps_; }

  const OccupancyGrid& map() const { return mapper_->grid(); }
  PlannerInput input(bool with_changes) const {
    PlannerInput in;
    in.map = &map();
    in.pose = pose_;
    in.scan = &scan_;
    in.dirty_lo = mapper_->last_lo();
    in.dirty_hi = mapper_->last_hi();
    in.changes = with_changes ? &mapper_->last_changes() : nullptr;
    return in;
  }
  CellIndex window_lo() const { return {map().origin_x(), map().origin_y()}; }
  CellIndex window_hi() const { return {map().origin_x() + map().width() - 1, map().origin_y() + map().height() - 1}; }
  Vec2 position() const { return pose_.position(); }

 private:
  std::mt19937_64 rng_;
  World world_;
  std::unique_ptr<Physics> physics_;
  std::unique_ptr<Lidar> lidar_;
  std::unique_ptr<Mapper> mapper_;
  Scan scan_;
  Pose2 pose_;
  int incremental_steps_ = 0;
};

struct WorldCase {
  const char* kind;
  uint64_t seed;
};
const WorldCase kWorlds[] = {{"maze", 3}, {"rooms", 5}, {"hazards", 7}, {"maze", 11}};
constexpr int kScans = 40;

// The first cell where two costmaps of the same map differ, or "".
std::string costmap_mismatch(const Costmap& a, const Costmap& b, const OccupancyGrid& map) {
  for (int i = 0; i < map.width() * map.height(); ++i) {
    if (a.dist2_at(i) != b.dist2_at(i) || a.extra_cost_at(i) != b.extra_cost_at(i)) {
      const CellIndex c = map.cell_at(i);
      return "cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + "): dist2 " + std::to_string(a.dist2_at(i)) +
             " vs " + std::to_string(b.dist2_at(i)) + ", extra " + std::to_string(a.extra_cost_at(i)) + " vs " +
             std::to_string(b.extra_cost_at(i));
    }
  }
  return "";
}

TEST(Incremental, CostmapEqualsAFullRecompute) {
  for (const WorldCase& w : kWorlds) {
    RandomScans s(w.kind, w.seed);
    Costmap by_changes{CostmapOptions{}}, by_box{CostmapOptions{}};
    for (int k = 0; k < kScans; ++k) {
      SCOPED_TRACE(std::string(w.kind) + " seed " + std::to_string(w.seed) + " scan " + std::to_string(k));
      s.step();
      const PlannerInput in = s.input(true);
      by_changes.update(s.map(), *in.changes);
      by_box.update(s.map(), in.dirty_lo, in.dirty_hi);
      Costmap full{CostmapOptions{}};
      full.update(s.map(), s.window_lo(), s.window_hi());
      ASSERT_EQ(costmap_mismatch(by_changes, full, s.map()), "") << "from the change list";
      ASSERT_EQ(costmap_mismatch(by_box, full, s.map()), "") << "from the dirty box";
    }
    EXPECT_GE(s.incremental_steps(), kScans / 2);
  }
}

TEST(Incremental, FrontierCellsEqualAFullRecompute) {
  const FrontierOptions o;
  for (const WorldCase& w : kWorlds) {
    RandomScans s(w.kind, w.seed);
    std::vector<uint8_t> by_changes, by_box;
    int gen_changes = -1, gen_box = -1;
    int frontier_cells = 0;
    for (int k = 0; k < kScans; ++k) {
      SCOPED_TRACE(std::string(w.kind) + " seed " + std::to_string(w.seed) + " scan " + std::to_string(k));
      s.step();
      update_frontier_cells(s.input(true), o, &gen_changes, &by_changes);
      update_frontier_cells(s.input(false), o, &gen_box, &by_box);
      std::vector<uint8_t> full(static_cast<size_t>(s.map().width()) * s.map().height(), 0);
      detect_frontier_cells(s.map(), s.window_lo(), s.window_hi(), o, &full);
      ASSERT_EQ(by_changes.size(), full.size());
      ASSERT_EQ(by_box.size(), full.size());
      for (size_t i = 0; i < full.size(); ++i) {
        const CellIndex c = s.map().cell_at(static_cast<int>(i));
        ASSERT_EQ(by_changes[i], full[i]) << "from the change list at (" << c.x << ", " << c.y << ")";
        ASSERT_EQ(by_box[i], full[i]) << "from the dirty box at (" << c.x << ", " << c.y << ")";
        frontier_cells += full[i];
      }
    }
    EXPECT_GT(frontier_cells, 0) << "the scans found no frontier: the test compares nothing";
  }
}

// mark_open_edge_groups's rule written out the plain way: every unknown
// region of the window flooded, open when it reaches the window's edge.
std::vector<uint8_t> open_edge_groups_by_full_flood(const OccupancyGrid& map, const std::vector<uint8_t>& flags,
                                                    int radius, int min_cells) {
  const int w = map.width(), h = map.height();
  std::vector<int> region(static_cast<size_t>(w) * h, -1);
  std::vector<uint8_t> region_open;
  for (int i = 0; i < w * h; ++i) {
    if (region[i] >= 0 || map.state_at(i) != CellState::kUnknown) continue;
    const int r = static_cast<int>(region_open.size());
    bool open = false;
    std::vector<int> stack{i};
    region[i] = r;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      const int x = j % w, y = j / w;
      open = open || x == 0 || y == 0 || x == w - 1 || y == h - 1;
      for (const auto& c : {std::pair{x - 1, y}, std::pair{x + 1, y}, std::pair{x, y - 1}, std::pair{x, y + 1}}) {
        if (c.first < 0 || c.second < 0 || c.first >= w || c.second >= h) continue;
        const int k = c.second * w + c.first;
        if (region[k] < 0 && map.state_at(k) == CellState::kUnknown) {
          region[k] = r;
          stack.push_back(k);
        }
      }
    }
    region_open.push_back(open);
  }
  std::vector<uint8_t> edge(region.size(), 0);
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      const int i = y * w + x;
      bool e = region[i] >= 0 && region_open[region[i]] && borders_free(map, i);
      for (int dy = -1; dy <= 1 && e; ++dy) {
        for (int dx = -1; dx <= 1 && e; ++dx) e = map.state_at(i + dy * w + dx) != CellState::kOccupied;
      }
      edge[i] = e;
    }
  }
  std::vector<int> group_of, sizes;
  group_frontier_cells(edge, w, h, radius, &group_of, &sizes);
  std::vector<uint8_t> out(edge.size(), 0);
  for (int i = 0; i < w * h; ++i) out[i] = flags[i] && edge[i] && sizes[group_of[i]] >= min_cells;
  return out;
}

// The open edge cells (the on-demand flood, with and without the known
// cells' box) against the whole-window flood, cell for cell.
TEST(Incremental, OpenEdgeCellsEqualAWholeWindowFlood) {
  const FrontierOptions o;
  for (const WorldCase& w : kWorlds) {
    RandomScans s(w.kind, w.seed);
    std::vector<uint8_t> flags;
    int generation = -1;
    KnownBounds bounds;
    int open_cells = 0;
    for (int k = 0; k < kScans; ++k) {
      SCOPED_TRACE(std::string(w.kind) + " seed " + std::to_string(w.seed) + " scan " + std::to_string(k));
      s.step();
      update_frontier_cells(s.input(true), o, &generation, &flags);
      bounds.update(s.input(true));
      for (const int min_cells : {1, 10}) {
        const std::vector<uint8_t> want = open_edge_groups_by_full_flood(s.map(), flags, 3, min_cells);
        std::vector<uint8_t> whole, boxed;
        mark_open_edge_groups(s.map(), flags, 3, min_cells, &whole);
        mark_open_edge_groups(s.map(), flags, 3, min_cells, &boxed, &bounds);
        ASSERT_EQ(whole, want);
        ASSERT_EQ(boxed, want);
        open_cells += static_cast<int>(std::count(want.begin(), want.end(), 1));
      }
    }
    EXPECT_GT(open_cells, 0) << "no open edge cell: the test compares nothing";
  }
}

TEST(Incremental, KnownBoundsEqualAFullRecompute) {
  for (const WorldCase& w : kWorlds) {
    RandomScans s(w.kind, w.seed);
    KnownBounds bounds;
    for (int k = 0; k < kScans; ++k) {
      SCOPED_TRACE(std::string(w.kind) + " seed " + std::to_string(w.seed) + " scan " + std::to_string(k));
      s.step();
      const bool valid = bounds.update(s.input(true));
      CellIndex lo, hi;
      ASSERT_EQ(valid, s.map().known_bounds(&lo, &hi));
      if (!valid) continue;
      EXPECT_EQ(bounds.lo().x, lo.x);
      EXPECT_EQ(bounds.lo().y, lo.y);
      EXPECT_EQ(bounds.hi().x, hi.x);
      ASSERT_EQ(bounds.hi().y, hi.y);
    }
    EXPECT_GE(s.incremental_steps(), kScans / 2);
  }
}

TEST(Incremental, PathFieldEqualsAFullRecompute) {
  for (const WorldCase& w : kWorlds) {
    RandomScans s(w.kind, w.seed);
    Costmap cm{CostmapOptions{}};
    PathField incremental;
    int reached = 0;
    Vec2 first;
    for (int k = 0; k < kScans; ++k) {
      SCOPED_TRACE(std::string(w.kind) + " seed " + std::to_string(w.seed) + " scan " + std::to_string(k));
      s.step();
      if (k == 0) first = s.position();
      // The first half expands from one place, as a robot does that stands
      // in one coarse cell while the map changes (the field is only
      // searched again when a cell's passability changed); the second half
      // from each scan's pose.
      const Vec2 from = k < kScans / 2 ? first : s.position();
      const PlannerInput in = s.input(true);
      cm.update(s.map(), s.window_lo(), s.window_hi());  // exact (its own test above)
      incremental.update(cm, 3, in.changes);
      incremental.expand(from);
      PathField full;
      full.update(cm, 3, nullptr);
      full.expand(from);
      for (int i = 0; i < s.map().width() * s.map().height(); ++i) {
        const Vec2 p = s.map().center_of(s.map().cell_at(i));
        const double a = incremental.distance_to(p), b = full.distance_to(p);
        ASSERT_EQ(a, b) << "at (" << p.x << ", " << p.y << ")";
        reached += b >= 0;
      }
    }
    EXPECT_GT(reached, 0) << "no cell reached: the test compares nothing";
  }
}

}  // namespace
}  // namespace hphs
