#include "planner/common/look_backlog.h"

#include <cmath>
#include <limits>

#include "planner/navigation/navigation.h"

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

void take_view_points(const NavigationOptions* navigation, LookBacklogOptions* o) {
  if (navigation == nullptr) return;
  o->view_range_m = navigation->view_point_range_m;
  o->view_min_from_robot_m = navigation->goal_tolerance_m;
}

void LookBacklog::add(Vec2 goal) {
  if (near_any(goals_, goal, options_.merge_radius_m) || near_any(tried_, goal, options_.merge_radius_m)) return;
  goals_.push_back(goal);
}

bool LookBacklog::next(const OccupancyGrid& map, Vec2 robot, Vec2* out, const Costmap* costmap) {
  if (exhausted()) return false;
  // The goals still worth a look: the frontier cell each aims at.
  std::vector<size_t> index;
  std::vector<Vec2> aim;
  size_t nearest = 0;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < goals_.size(); ++i) {
    const double d = distance(goals_[i], robot);
    Vec2 cell;
    if (d > options_.max_distance_m || !frontier_cell_near(map, goals_[i], options_.window_half_m, &cell)) continue;
    if (d < nearest_d) {
      nearest_d = d;
      nearest = index.size();
    }
    index.push_back(i);
    aim.push_back(cell);
  }
  if (index.empty()) return false;
  size_t pick = nearest;
  if (costmap != nullptr && options_.view_range_m > 0.0 && index.size() > 1) {
    CellIndex start;
    if (GridSearch::start_near(*costmap, robot, &start)) {
      std::vector<CellIndex> cells;
      for (const Vec2& p : aim) cells.push_back(map.cell_of(p));
      CellIndex view;
      const int k = nearest_view_point(&search_, *costmap, start, robot, cells, options_.view_range_m,
                                       options_.view_min_from_robot_m, &view);
      if (k >= 0) pick = static_cast<size_t>(k);
    }
  }
  *out = aim[pick];
  tried_.push_back(goals_[index[pick]]);
  goals_.erase(goals_.begin() + static_cast<long>(index[pick]));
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
