// Rays cast from one cell, as offsets from it, merged into a prefix tree of
// cells: rays that leave the cell in nearly the same direction share their
// first cells (360 rays of 10 m cross a few hundred distinct cells within a
// metre, where they make thousands of steps), and a walk that stops all
// rays through a cell at once stops them by skipping that cell's subtree.
// Used where many rays are cast from many cells (the ground truth's
// observable-area sweep) or every cycle (the phantom-frontier looks).
#pragma once

#include <vector>

#include "sim/core/occupancy_grid.h"

namespace hphs {

struct RayTreeNode {
  CellIndex offset;  // the cell, from the rays' origin
  int skip = 0;      // the index just past this node's subtree
  int depth = 0;     // cells before it on its rays (0: next to the origin)
};

// The rays (each a sequence of cell offsets from the origin, the origin
// itself not included) merged and laid out depth first. Walking the result
// in order, and jumping to `skip` where a ray would stop at (or after) a
// node, visits exactly the cells the rays visit one by one, each once.
std::vector<RayTreeNode> build_ray_tree(const std::vector<std::vector<CellIndex>>& rays);

}  // namespace hphs
