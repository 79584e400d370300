#include "sim/core/ray_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

namespace hphs {
namespace {

// The tree must stand for the rays it merges: on a grid with random
// obstacles, walking it (skipping a subtree at a blocked cell) reaches
// exactly the cells that the rays reach one by one, each ray stopping at
// the first blocked cell, which it still reaches.
TEST(RayTree, WalkingItReachesWhatTheRaysReachOneByOne) {
  std::vector<std::vector<CellIndex>> rays;
  size_t steps = 0;
  for (int k = 0; k < 180; ++k) {
    const double a = 2.0 * M_PI * k / 180;
    const CellIndex to{static_cast<int>(std::lround(25 * std::cos(a))), static_cast<int>(std::lround(25 * std::sin(a)))};
    rays.emplace_back();
    walk_line({0, 0}, to, [&](CellIndex c) {
      if (c != CellIndex{0, 0}) rays.back().push_back(c);
      return true;
    });
    steps += rays.back().size();
  }
  const std::vector<RayTreeNode> tree = build_ray_tree(rays);
  EXPECT_LT(tree.size(), steps * 3 / 4) << "rays from one cell share their first cells";
  // A node's first child (the next node, inside its subtree) lies one cell deeper.
  for (size_t q = 0; q + 1 < tree.size(); ++q) {
    if (static_cast<size_t>(tree[q].skip) > q + 1) {
      EXPECT_EQ(tree[q + 1].depth, tree[q].depth + 1);
    }
  }
  EXPECT_EQ(tree[0].depth, 0);

  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::set<std::pair<int, int>> blocked;
    std::bernoulli_distribution wall(0.04 + 0.01 * trial);
    for (int y = -30; y <= 30; ++y) {
      for (int x = -30; x <= 30; ++x) {
        if ((x != 0 || y != 0) && wall(rng)) blocked.insert({x, y});
      }
    }
    std::set<std::pair<int, int>> one_by_one, walked;
    for (const auto& ray : rays) {
      for (const CellIndex& c : ray) {
        one_by_one.insert({c.x, c.y});
        if (blocked.count({c.x, c.y})) break;
      }
    }
    for (size_t q = 0; q < tree.size();) {
      const CellIndex c = tree[q].offset;
      walked.insert({c.x, c.y});
      q = blocked.count({c.x, c.y}) ? static_cast<size_t>(tree[q].skip) : q + 1;
    }
    EXPECT_EQ(walked, one_by_one) << "trial " << trial;
  }
}

}  // namespace
}  // namespace hphs
