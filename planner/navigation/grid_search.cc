#include "planner/navigation/grid_search.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>

namespace hphs {

namespace {
// Where a search from cell `start` may go: traversable cells, and near the
// start also lethal ones the body still fits in, but only on the way out:
// from a lethal cell to one strictly farther from every obstacle (the
// robot can leave the way it came; see CostmapOptions::escape_radius_m).
struct Passable {
  Passable(const Costmap& cm, int start)
      : cm(cm),
        w(cm.map().width()),
        sx(start % w),
        sy(start / w),
        escape(static_cast<int>(cm.options().escape_radius_m / cm.map().resolution())) {}
  // The start cell itself.
  bool operator()(int j) const { return cm.traversable_at(j) || cm.clear_at(j); }
  // A step from cell i to its neighbour j.
  bool operator()(int i, int j) const {
    if (cm.traversable_at(j)) return true;
    // The cheap tests first (a step from a traversable cell is most steps),
    // the cell's coordinates, two divisions, last.
    if (cm.traversable_at(i) || !cm.clear_at(j) || cm.dist2_at(j) <= cm.dist2_at(i)) return false;
    return in_escape_box(j);
  }
  // Cell j lies within the escape radius of the start (Chebyshev, cells).
  bool in_escape_box(int j) const { return std::abs(j % w - sx) <= escape && std::abs(j / w - sy) <= escape; }
  const Costmap& cm;
  int w, sx, sy, escape;
};

// GridSearch::astar's flood from the goal: settled cells of the search per
// cell of the flood, and the flood's size at which it gives up (a goal cut
// off in a pocket larger than that is found out by the search alone). They
// bound what the flood adds to a search that succeeds.
constexpr int kFloodStride = 4;
constexpr size_t kFloodMaxCells = 8192;
// The flood starts once the search has settled this many cells: a short
// search, most of a run's, pays nothing for it.
constexpr int kFloodAfter = 1024;

float octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return static_cast<float>(std::max(dx, dy) + (1.41421356 - 1.0) * std::min(dx, dy));
}
}  // namespace

bool GridSearch::astar(const Costmap& cm, CellIndex start, CellIndex goal,
                       std::vector<CellIndex>* path, const std::vector<uint8_t>* trail) {
  path->clear();
  const OccupancyGrid& map = cm.map();
  if (!map.contains(start) || !map.contains(goal)) return false;
  const int s = map.index(start), t = map.index(goal);
  const Passable passable(cm, s);
  if (!passable(s) || !cm.traversable_at(t)) return false;
  // The goal in local cells; the heuristic is the octile distance to it.
  const int gx = goal.x - map.origin_x(), gy = goal.y - map.origin_y();
  const bool with_trail = trail != nullptr;
  // A goal the robot cannot reach costs a failed search every cell the robot
  // can reach (indoor 2: 57k cells, where the pocket round the goal was 500).
  // So a breadth-first flood runs backwards from the goal beside the search
  // (from its kFloodAfter-th settled cell on), one cell for every
  // kFloodStride cells the search settles, through every
  // cell a step may enter (over-approximated: the escape box whole). If it
  // runs dry before it meets the start, no path exists and the search stops;
  // if it meets the start or grows to kFloodMaxCells, it stops and the
  // search goes on alone. Either way the answer, and the path, are the
  // search's own.
  const int w = map.width(), h = map.height();
  new_flood(static_cast<size_t>(w) * h);
  const auto enterable = [&](int i) {
    if (cm.traversable_at(i)) return true;
    if (with_trail && (*trail)[i] && map.state_at(i) != CellState::kOccupied) return true;
    return cm.clear_at(i) && passable.in_escape_box(i);
  };
  queue_.assign(1, t);
  reached_[t] = reach_id_;
  size_t head = 0;
  bool flooding = true;  // false once the flood met the start or grew too large
  int settled = 0, stride = 0;
  // One cell of the flood; false when it ran dry (the goal is cut off).
  const auto flood_step = [&]() {
    if (head == queue_.size()) return false;
    if (queue_.size() >= kFloodMaxCells) {
      flooding = false;
      return true;
    }
    const int j = queue_[head++];
    const int x = j % w, y = j / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int i = ny * w + nx;
      if (reached_[i] == reach_id_) continue;
      if (i == s) {
        flooding = false;
        return true;
      }
      if (!enterable(i)) continue;
      reached_[i] = reach_id_;
      queue_.push_back(i);
    }
    return true;
  };
  search_.run(
      w, h, s, octile(goal.x - start.x, goal.y - start.y),
      [&](int i, int j, int k) {
        const bool ok = passable(i, j) || (with_trail && (*trail)[j] && map.state_at(j) != CellState::kOccupied);
        return ok ? kNeighbourStep[k] * (1.0f + cm.extra_cost_at(j)) : -1.0f;
      },
      [&](int x, int y) { return octile(gx - x, gy - y); },
      [&](int i, float) {
        if (i == t) return false;
        if (++settled > kFloodAfter && flooding && ++stride == kFloodStride) {
          stride = 0;
          return flood_step();
        }
        return true;
      });
  if (!search_.settled(t)) return false;
  for (int i = t; i != -1; i = search_.parent(i)) path->push_back(map.cell_at(i));
  std::reverse(path->begin(), path->end());
  return true;
}

void GridSearch::dijkstra(const Costmap& cm, CellIndex start, double max_distance_m,
                          const std::function<bool(CellIndex, double)>& visit, bool known_free_only) {
  const OccupancyGrid& map = cm.map();
  if (!map.contains(start)) return;
  const int s = map.index(start);
  const Passable passable(cm, s);
  if (!passable(s)) return;
  const float res = static_cast<float>(map.resolution());
  search_.run(
      map.width(), map.height(), s, 0.0f,
      [&](int i, int j, int k) {
        if (!passable(i, j) || (known_free_only && map.state_at(j) != CellState::kFree)) return -1.0f;
        return kNeighbourStep[k] * (1.0f + cm.extra_cost_at(j));
      },
      [](int, int) { return 0.0f; }, [&](int i, float g) { return visit(map.cell_at(i), g * res); },
      static_cast<float>(max_distance_m / map.resolution()));
}

void GridSearch::new_flood(size_t cells) {
  if (reached_.size() != cells) {
    reached_.assign(cells, 0);
    reach_id_ = 0;
  }
  if (++reach_id_ == 0) {  // after 4 billion floods
    std::fill(reached_.begin(), reached_.end(), 0);
    reach_id_ = 1;
  }
}

void GridSearch::reachable(const Costmap& cm, CellIndex start, const std::function<bool(CellIndex)>& visit) {
  const OccupancyGrid& map = cm.map();
  if (!map.contains(start)) return;
  const int s = map.index(start);
  const Passable passable(cm, s);
  if (!passable(s)) return;
  const int w = map.width(), h = map.height();
  new_flood(static_cast<size_t>(w) * h);
  queue_.assign(1, s);
  reached_[s] = reach_id_;
  for (size_t head = 0; head < queue_.size(); ++head) {
    const int i = queue_[head];
    if (!visit(map.cell_at(i))) return;
    const int x = i % w, y = i / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int j = ny * w + nx;
      if (reached_[j] == reach_id_ || !passable(i, j)) continue;
      reached_[j] = reach_id_;
      queue_.push_back(j);
    }
  }
}

double GridSearch::settled_distance(const Costmap& cm, CellIndex c) const {
  const OccupancyGrid& map = cm.map();
  if (!map.contains(c)) return -1.0;
  const int i = map.index(c);
  if (!search_.settled(i)) return -1.0;
  return search_.cost(i) * map.resolution();
}

bool GridSearch::nearest_traversable(const Costmap& cm, CellIndex c, double radius_m,
                                     CellIndex* out) {
  const OccupancyGrid& map = cm.map();
  int r = static_cast<int>(std::ceil(radius_m / map.resolution()));
  int best_d2 = r * r + 1;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      int d2 = dx * dx + dy * dy;
      if (d2 >= best_d2) continue;
      CellIndex q{c.x + dx, c.y + dy};
      if (!map.contains(q) || !cm.traversable_at(map.index(q))) continue;
      // Not across a wall: the cell must see c through no occupied cell
      // (the nearest cell behind a wall is a long way round, and the goal
      // is not in sight from it).
      bool seen = true;
      walk_line(q, c, [&](CellIndex k) {
        if (k.x == c.x && k.y == c.y) return true;  // c itself may be a mapped obstacle
        seen = !map.contains(k) || map.state_at(map.index(k)) != CellState::kOccupied;
        return seen;
      });
      if (!seen) continue;
      best_d2 = d2;
      *out = q;
    }
  }
  return best_d2 <= r * r;
}

bool GridSearch::start_near(const Costmap& costmap, Vec2 p, CellIndex* start) {
  const OccupancyGrid& map = costmap.map();
  *start = map.cell_of(p);
  if (!map.contains(*start)) return false;
  return costmap.clear_at(map.index(*start)) || nearest_traversable(costmap, *start, 1.0, start);
}

}  // namespace hphs
