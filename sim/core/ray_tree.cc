#include "sim/core/ray_tree.h"

#include <utility>

namespace hphs {

std::vector<RayTreeNode> build_ray_tree(const std::vector<std::vector<CellIndex>>& rays) {
  struct Node {
    CellIndex offset;
    std::vector<int> children;
  };
  std::vector<Node> trie(1);  // the root: the origin
  for (const std::vector<CellIndex>& ray : rays) {
    int node = 0;
    for (const CellIndex& c : ray) {
      int next = -1;
      for (int child : trie[node].children) {
        if (trie[child].offset == c) next = child;
      }
      if (next < 0) {
        next = static_cast<int>(trie.size());
        trie[node].children.push_back(next);
        trie.push_back(Node{c, {}});
      }
      node = next;
    }
  }
  std::vector<RayTreeNode> out;
  out.reserve(trie.size() - 1);
  std::vector<std::pair<int, size_t>> dfs{{0, 0}};  // node, next child
  std::vector<size_t> open;                          // where the nodes on `dfs` (but the root) lie in `out`
  while (!dfs.empty()) {
    const int node = dfs.back().first;
    const size_t cursor = dfs.back().second++;
    if (cursor < trie[node].children.size()) {
      const int child = trie[node].children[cursor];
      open.push_back(out.size());
      out.push_back({trie[child].offset, 0, static_cast<int>(open.size()) - 1});
      dfs.push_back({child, 0});
      continue;
    }
    if (node != 0) {
      out[open.back()].skip = static_cast<int>(out.size());
      open.pop_back();
    }
    dfs.pop_back();
  }
  return out;
}

}  // namespace hphs
