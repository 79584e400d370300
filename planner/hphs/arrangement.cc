#include "planner/hphs/arrangement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planner/common/tour.h"

namespace hphs {

std::vector<Subregion> segment(const Box2& b, int n_w, int n_h) {
  std::vector<Subregion> out;
  const double w = (b.max_x - b.min_x) / n_w, h = (b.max_y - b.min_y) / n_h;
  for (int j = 0; j < n_h; ++j) {
    for (int i = 0; i < n_w; ++i) {
      Subregion s;
      s.box = {b.min_x + i * w, b.min_y + j * h, b.min_x + (i + 1) * w, b.min_y + (j + 1) * h};
      s.center = {0.5 * (s.box.min_x + s.box.max_x), 0.5 * (s.box.min_y + s.box.max_y)};
      out.push_back(s);
    }
  }
  return out;
}

double revenue(const std::vector<Vec2>& order, Vec2 robot, const std::vector<Vec2>& previous,
               const ArrangementOptions& o, double first_leg) {
  double sum = 0.0;
  double d = 0.0;
  for (size_t i = 0; i < order.size(); ++i) {
    // Eq. 4: lambda3 * E(robot, c_0) + E(c_0, c_1) + ... + E(c_{i-1}, c_i).
    if (i == 0) {
      d = o.lambda3 * (first_leg >= 0.0 ? first_leg : distance(robot, order[0]));
    } else {
      d += distance(order[i - 1], order[i]);
    }
    sum += std::exp(-o.lambda1 * d);
  }
  double similarity = o.lambda2 > 0.0 ? std::exp(-o.lambda2 * dtw(order, previous)) : 1.0;
  return similarity * sum;  // Eq. 3
}

std::vector<int> arrange(const std::vector<Vec2>& centres, Vec2 robot, const std::vector<Vec2>& previous,
                         const ArrangementOptions& o, const std::vector<double>& first_leg) {
  auto leg = [&](int a) { return first_leg.empty() ? distance(robot, centres[a]) : first_leg[a]; };
  if (o.tour) {
    const size_t n = centres.size();
    DistanceMatrix d(n + 1, std::vector<double>(n + 1, 0.0));  // node 0: the robot
    for (size_t i = 0; i < n; ++i) {
      d[0][i + 1] = d[i + 1][0] = leg(static_cast<int>(i));
      for (size_t j = 0; j < n; ++j) d[i + 1][j + 1] = distance(centres[i], centres[j]);
    }
    std::vector<int> t = plan_tour(d);
    std::vector<int> out;
    for (size_t i = 1; i < t.size(); ++i) out.push_back(t[i] - 1);
    return out;
  }
  std::vector<int> idx(centres.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return leg(a) < leg(b); });
  const size_t k = std::min(idx.size(), static_cast<size_t>(std::max(1, o.exact_count)));
  std::vector<int> head(idx.begin(), idx.begin() + static_cast<long>(k));
  std::vector<int> rest(idx.begin() + static_cast<long>(k), idx.end());
  // The previous order, cut to the same length, is what DTW compares with.
  std::vector<Vec2> prev(previous.begin(), previous.begin() + static_cast<long>(std::min(previous.size(), k)));
  std::sort(head.begin(), head.end());
  std::vector<int> best = head;
  double best_rev = -1.0;
  std::vector<Vec2> order(k);
  do {
    for (size_t i = 0; i < k; ++i) order[i] = centres[head[i]];
    double rev = revenue(order, robot, prev, o, first_leg.empty() ? -1.0 : first_leg[head[0]]);
    if (rev > best_rev + 1e-12) {
      best_rev = rev;
      best = head;
    }
  } while (std::next_permutation(head.begin(), head.end()));
  // The rest: nearest neighbour from the last of the exact part.
  while (!rest.empty()) {
    Vec2 from = best.empty() ? robot : centres[best.back()];
    auto it = std::min_element(rest.begin(), rest.end(), [&](int a, int b) {
      return distance(from, centres[a]) < distance(from, centres[b]);
    });
    best.push_back(*it);
    rest.erase(it);
  }
  return best;
}

}  // namespace hphs
