#include "planner/common/coverage.h"

#include <algorithm>
#include <cmath>

namespace hphs {

void visible_cells(const SightRaster& r, int cx, int cy, double range_cells, int rays, std::vector<int>* out,
                   std::vector<uint32_t>* stamp, uint32_t* stamp_id) {
  out->clear();
  if (stamp->size() != r.blocked.size()) {
    stamp->assign(r.blocked.size(), 0);
    *stamp_id = 0;
  }
  const uint32_t id = ++*stamp_id;
  const double ox = cx + 0.5, oy = cy + 0.5;
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * M_PI * k / rays;
    const double dx = std::cos(a), dy = std::sin(a);
    for (double t = 0.0; t <= range_cells; t += 0.5) {
      int x = static_cast<int>(std::floor(ox + t * dx)), y = static_cast<int>(std::floor(oy + t * dy));
      if (x < 0 || y < 0 || x >= r.width || y >= r.height) break;
      int i = y * r.width + x;
      if ((*stamp)[i] != id) {
        (*stamp)[i] = id;
        out->push_back(i);
      }
      if (r.blocked[i]) break;
    }
  }
}

std::vector<int> greedy_cover(const std::vector<std::vector<int>>& sets, int n_elements, int min_gain,
                              double target_fraction, int top_k, std::mt19937_64* rng) {
  std::vector<uint8_t> covered(n_elements, 0), coverable(n_elements, 0);
  int n_coverable = 0;
  for (const auto& s : sets) {
    for (int e : s) {
      if (!coverable[e]) {
        coverable[e] = 1;
        ++n_coverable;
      }
    }
  }
  std::vector<int> chosen;
  std::vector<uint8_t> used(sets.size(), 0);
  int n_covered = 0;
  const int target = static_cast<int>(std::ceil(target_fraction * n_coverable));
  std::vector<std::pair<int, int>> gains;  // (-gain, set)
  while (n_covered < target) {
    gains.clear();
    for (size_t i = 0; i < sets.size(); ++i) {
      if (used[i]) continue;
      int g = 0;
      for (int e : sets[i]) g += !covered[e];
      if (g >= std::max(min_gain, 1)) gains.push_back({-g, static_cast<int>(i)});
    }
    if (gains.empty()) break;
    int k = std::min<int>(std::max(top_k, 1), static_cast<int>(gains.size()));
    std::partial_sort(gains.begin(), gains.begin() + k, gains.end());
    int pick = 0;
    if (k > 1 && rng != nullptr) pick = std::uniform_int_distribution<int>(0, k - 1)(*rng);
    int s = gains[pick].second;
    used[s] = 1;
    chosen.push_back(s);
    for (int e : sets[s]) {
      if (!covered[e]) {
        covered[e] = 1;
        ++n_covered;
      }
    }
  }
  return chosen;
}

}  // namespace hphs
