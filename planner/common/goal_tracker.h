// The goal bookkeeping every planner needs, once: the goal it has handed
// navigation (with the id navigation's reports carry back), when it was
// set, and the places given up on.
//
// A planner hands a goal over with go() or look_at(), which give it a new
// id; navigation echoes the id in each NavEvent about that goal, so
// about() picks the planner's own reports by id, not by comparing
// coordinates. A planner that drops its goal (given up, timed out) ignores
// every later report about it, even one for a goal at the same place.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/common/planner.h"
#include "sim/core/geometry.h"

namespace hphs {

// The same point: a candidate that is the goal held (both come from one
// computation, so they are equal to the last bit, not merely close).
inline bool same_point(Vec2 a, Vec2 b) { return distance(a, b) < 1e-9; }

class GoalTracker {
 public:
  // Hands navigation the goal p, set at time t (s): a new id.
  PlannerDecision go(Vec2 p, double t) { return hand_over(p, t, /*look=*/false); }
  // The same, to be looked at from a view point if no path reaches it
  // (PlannerDecision::look_at).
  PlannerDecision look_at(Vec2 p, double t) { return hand_over(p, t, /*look=*/true); }

  // No goal held any more; navigation's later reports about it are ignored.
  void drop() { active_ = false; }

  bool active() const { return active_; }
  Vec2 goal() const { return goal_; }
  double since_s() const { return since_s_; }
  uint64_t id() const { return id_; }
  // The goal held is p (same_point).
  bool holds(Vec2 p) const { return active_ && same_point(p, goal_); }
  // The report is about the goal held now.
  bool about(const NavEvent& e) const { return active_ && e.goal_id == id_; }

 private:
  PlannerDecision hand_over(Vec2 p, double t, bool look) {
    active_ = true;
    goal_ = p;
    since_s_ = t;
    id_ = ++last_id_;
    PlannerDecision d = look ? PlannerDecision::look_at(p) : PlannerDecision::go(p);
    d.goal_id = id_;
    return d;
  }
  bool active_ = false;
  Vec2 goal_;
  double since_s_ = 0.0;
  uint64_t id_ = 0;
  uint64_t last_id_ = 0;
};

// Places a planner gave up on: a candidate within `radius_m` of one is
// not offered again.
class Blacklist {
 public:
  void add(Vec2 p) { points_.push_back(p); }
  bool near(Vec2 p, double radius_m) const {
    for (const Vec2& b : points_) {
      if (distance(p, b) < radius_m) return true;
    }
    return false;
  }
  const std::vector<Vec2>& points() const { return points_; }
  bool empty() const { return points_.empty(); }

 private:
  std::vector<Vec2> points_;
};

}  // namespace hphs
