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

#include <array>
#include <cstdint>
#include <vector>

#include "planner/common/planner.h"
#include "sim/core/geometry.h"

namespace hphs {

// The same point: a candidate that is the goal held (both come from one
// computation, so they are equal to the last bit, not merely close).
inline bool same_point(Vec2 a, Vec2 b) { return distance(a, b) < 1e-9; }

// The last three targets a planner handed over, to tell an oscillation:
// having gone A, B, A, it would now go to B again. Two targets whose
// order flips with the robot's position (each step toward one makes the
// other the better) hold the robot in place between them.
class SwitchHistory {
 public:
  // Going to `next` while holding `current` repeats the last switch back.
  bool repeats(Vec2 current, Vec2 next) const {
    return count_ >= 3 && same_point(current, last_[2]) && same_point(last_[0], last_[2]) &&
           same_point(next, last_[1]) && !same_point(next, current);
  }
  void record(Vec2 target) {
    last_ = {last_[1], last_[2], target};
    if (count_ < 3) ++count_;
  }

 private:
  std::array<Vec2, 3> last_{};  // oldest first
  int count_ = 0;
};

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

// Goals navigation found unreachable one after another, none reached in
// between. A planner whose every goal for `patience_s`, kMinGoals of them
// at least, failed so has nothing left it can reach: each place it can
// still name lies beyond what its map lets it pass (with a drifting pose,
// beyond passages its own map has closed). It ends the exploration instead
// of naming one unreachable place after another until the run's watchdog
// calls it stuck, as explore_lite stops once every frontier it finds is
// blacklisted. Both bounds are needed; measured on hazards soak worlds with
// a perfect pose (HPHS, each streak then ended by a goal reached and the
// run went on to >= 99.6 %): 120 failures within 15 s (world 135, LiDAR
// samples past a slit), 45 over 65 s and 31 over 109 s (worlds 138, 63).
// With the typical noise level and scan matching the streaks that ended
// runs `stuck` were 510 failures over 246 s (office, frontier) and about
// 1500 over 250 s (maze, HPHS). patience_s <= 0: never.
class UnreachableStreak {
 public:
  static constexpr int kMinGoals = 100;
  // e about the planner's own goal, at time t (s).
  void record(const NavEvent& e, double t) {
    if (e.kind != NavEvent::Kind::kUnreachable) {
      count_ = 0;
      return;
    }
    if (count_++ == 0) since_s_ = t;
  }
  bool exhausted(double t, double patience_s) const {
    return patience_s > 0.0 && count_ >= kMinGoals && t - since_s_ >= patience_s;
  }
  int count() const { return count_; }

 private:
  int count_ = 0;
  double since_s_ = 0.0;  // the streak's first failure (s)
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
