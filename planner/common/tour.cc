#include "planner/common/tour.h"

#include <algorithm>

namespace hphs {

namespace {
constexpr double kEps = 1e-9;

// What reversing o[i..j] changes inside the run: nothing for a symmetric
// matrix; for one whose entries differ by direction (distances from
// separate float searches differ in their last bits), the difference.
// Every move is taken only if the whole tour gets shorter, so the searches
// end: a gain that ignored it let a move and its reverse both look like
// gains, and the oracle's tour was improved for ever.
double reversal_change(const std::vector<int>& o, int i, int j, const DistanceMatrix& d) {
  double change = 0.0;
  for (int m = i; m < j; ++m) change += d[o[m + 1]][o[m]] - d[o[m]][o[m + 1]];
  return change;
}
}

double tour_length(const std::vector<int>& order, const DistanceMatrix& d) {
  double s = 0.0;
  for (size_t i = 1; i < order.size(); ++i) s += d[order[i - 1]][order[i]];
  return s;
}

void improve_two_opt(std::vector<int>* order, const DistanceMatrix& d, bool fixed_end) {
  std::vector<int>& o = *order;
  const int n = static_cast<int>(o.size());
  bool improved = true;
  while (improved) {
    improved = false;
    // Reverse o[i..j]: edges (i-1, i) and (j, j+1) become (i-1, j), (i, j+1).
    for (int i = 1; i < n - 1; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (fixed_end && j == n - 1) continue;
        double before = d[o[i - 1]][o[i]] + (j + 1 < n ? d[o[j]][o[j + 1]] : 0.0);
        double after = d[o[i - 1]][o[j]] + (j + 1 < n ? d[o[i]][o[j + 1]] : 0.0);
        if (after < before - kEps && after + reversal_change(o, i, j, d) < before - kEps) {
          std::reverse(o.begin() + i, o.begin() + j + 1);
          improved = true;
        }
      }
    }
  }
}

void improve_or_opt(std::vector<int>* order, const DistanceMatrix& d, bool fixed_end) {
  std::vector<int>& o = *order;
  const int n = static_cast<int>(o.size());
  const int last_movable = fixed_end ? n - 2 : n - 1;
  bool improved = true;
  while (improved) {
    improved = false;
    for (int len = 1; len <= 3 && !improved; ++len) {
      for (int i = 1; i + len - 1 <= last_movable && !improved; ++i) {
        const int j = i + len - 1;  // the run o[i..j]
        const int prev = o[i - 1];
        const int next = j + 1 < n ? o[j + 1] : -1;
        double removed = d[prev][o[i]] + (next >= 0 ? d[o[j]][next] : 0.0) - (next >= 0 ? d[prev][next] : 0.0);
        // Insert between o[k] and o[k+1] (k outside the run), either way round.
        for (int k = 0; k < n && !improved; ++k) {
          if (k >= i - 1 && k <= j) continue;
          if (fixed_end && k == n - 1) continue;
          const int a = o[k];
          const int b = k + 1 < n ? o[k + 1] : -1;
          for (int flip = 0; flip < 2 && !improved; ++flip) {
            int first = flip ? o[j] : o[i], second = flip ? o[i] : o[j];
            double added = d[a][first] + (b >= 0 ? d[second][b] - d[a][b] : 0.0);
            if (added < removed - kEps && (!flip || added + reversal_change(o, i, j, d) < removed - kEps)) {
              std::vector<int> run(o.begin() + i, o.begin() + j + 1);
              if (flip) std::reverse(run.begin(), run.end());
              o.erase(o.begin() + i, o.begin() + j + 1);
              int at = k < i ? k + 1 : k + 1 - len;
              o.insert(o.begin() + at, run.begin(), run.end());
              improved = true;
            }
          }
        }
      }
    }
  }
}

std::vector<int> plan_tour(const DistanceMatrix& d, int end) {
  const int n = static_cast<int>(d.size());
  if (n == 0) return {};
  std::vector<int> order{0};
  std::vector<bool> used(n, false);
  used[0] = true;
  if (end >= 0) used[end] = true;
  for (int step = 1; step < n - (end >= 0 && end != 0 ? 1 : 0); ++step) {
    int cur = order.back(), best = -1;
    for (int k = 0; k < n; ++k) {
      if (!used[k] && (best < 0 || d[cur][k] < d[cur][best])) best = k;
    }
    if (best < 0) break;
    used[best] = true;
    order.push_back(best);
  }
  const bool fixed = end >= 0 && end != 0;
  if (fixed) order.push_back(end);
  double len = tour_length(order, d);
  for (;;) {
    improve_two_opt(&order, d, fixed);
    improve_or_opt(&order, d, fixed);
    double now = tour_length(order, d);
    if (now >= len - kEps) break;
    len = now;
  }
  return order;
}

}  // namespace hphs
