#include "planner/common/look_backlog.h"

#include <cmath>
#include <limits>

namespace hphs {

namespace {

bool near_any(const std::vector<Vec2>& points, Vec2 p, double r) {
  for (const Vec2& q : points) {
    if (distance(p, q) < r) return true;
  }
  return false;
}

// The frontier cell (borders_unknown) nearest to p
// inside the window, or false. A look aims at it rather than at p: p may
// have been mapped since, and navigation's view test follows the line
// through the goal into the unknown just past it.
bool frontier_cell_near(const OccupancyGrid& map, Vec2 p, double half_m, Vec2* out) {
  const CellIndex c = map.cell_of(p);
  const int half = static_cast<int>(std::ceil(half_m / map.resolution()));
  int best = -1;
  for (int dy = -half; dy <= half; ++dy) {
    for (int dx = -half; dx <= half; ++dx) {
      const CellIndex q{c.x + dx, c.y + dy};
      const int d = dx * dx + dy * dy;
      if ((best < 0 || d < best) && borders_unknown(map, q)) {
        best = d;
        *out = map.center_of(q);
      }
    }
  }
  return best >= 0;
}

}  // namespace

void LookBacklog::add(Vec2 goal) {
  if (near_any(goals_, goal, options_.merge_radius_m) || near_any(tried_, goal, options_.merge_radius_m)) return;
  goals_.push_back(goal);
}

bool LookBacklog::next(const OccupancyGrid& map, Vec2 robot, Vec2* out) {
  if (exhausted()) return false;
  size_t best = goals_.size();
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < goals_.size(); ++i) {
    const double d = distance(goals_[i], robot);
    Vec2 cell;
    if (d < best_d && d <= options_.max_distance_m && frontier_cell_near(map, goals_[i], options_.window_half_m, &cell)) {
      best_d = d;
      best = i;
      *out = cell;
    }
  }
  if (best == goals_.size()) return false;
  tried_.push_back(goals_[best]);
  goals_.erase(goals_.begin() + static_cast<long>(best));
  return true;
}

void LookBacklog::looked(bool reached, int known_gain) {
  if (known_gain >= options_.min_gain_cells) {
    strikes_ = 0;
  } else if (reached) {
    ++strikes_;
  }
}

bool borders_unknown(const OccupancyGrid& map, CellIndex c) {
  if (map.state(c) != CellState::kFree) return false;
  for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1},
                            CellIndex{c.x, c.y - 1}}) {
    if (map.state(n) == CellState::kUnknown) return true;
  }
  return false;
}

int known_cell_count(const OccupancyGrid& map) {
  int n = 0;
  const int cells = map.width() * map.height();
  for (int i = 0; i < cells; ++i) n += map.state_at(i) != CellState::kUnknown;
  return n;
}

}  // namespace hphs
