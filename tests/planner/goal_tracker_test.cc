#include "planner/common/goal_tracker.h"

#include <gtest/gtest.h>

namespace hphs {
namespace {

NavEvent report(NavEvent::Kind kind, const PlannerDecision& d) { return {kind, d.goal, d.goal_id}; }

TEST(GoalTracker, EachGoalGetsANewIdAndOnlyItsReportsMatch) {
  GoalTracker t;
  EXPECT_FALSE(t.active());
  const PlannerDecision a = t.go({1.0, 2.0}, 0.5);
  EXPECT_EQ(a.kind, PlannerDecision::Kind::kGoal);
  EXPECT_FALSE(a.look);
  EXPECT_TRUE(t.active());
  EXPECT_EQ(t.since_s(), 0.5);
  EXPECT_TRUE(t.about(report(NavEvent::Kind::kReached, a)));
  // The same place handed over again is another goal: the first one's
  // report no longer matches.
  const PlannerDecision b = t.look_at({1.0, 2.0}, 1.0);
  EXPECT_TRUE(b.look);
  EXPECT_NE(a.goal_id, b.goal_id);
  EXPECT_FALSE(t.about(report(NavEvent::Kind::kReached, a)));
  EXPECT_TRUE(t.about(report(NavEvent::Kind::kUnreachable, b)));
  EXPECT_TRUE(t.holds({1.0, 2.0}));
  EXPECT_FALSE(t.holds({1.0, 2.1}));
  // A dropped goal's reports are ignored.
  t.drop();
  EXPECT_FALSE(t.about(report(NavEvent::Kind::kReached, b)));
  EXPECT_FALSE(t.holds({1.0, 2.0}));
}

// The streak runs from the first of the unreachable reports in a row; a
// goal reached ends it; it needs kMinGoals failures and the patience.
TEST(UnreachableStreak, EveryGoalUnreachableForThePatienceEndsTheExploration) {
  UnreachableStreak s;
  const NavEvent fail{NavEvent::Kind::kUnreachable, {1.0, 2.0}, 1};
  const NavEvent reached{NavEvent::Kind::kReached, {1.0, 2.0}, 2};
  const int n = UnreachableStreak::kMinGoals;
  // Many failures in a short time are not yet a streak (HPHS trying LiDAR
  // samples past a slit one a cycle) ...
  for (int i = 0; i < n; ++i) s.record(fail, 10.0 + 0.1 * i);
  EXPECT_FALSE(s.exhausted(10.0 + 0.1 * n, 60.0));
  // ... they are once the patience has run out with no goal reached.
  EXPECT_TRUE(s.exhausted(70.0, 60.0));
  EXPECT_FALSE(s.exhausted(70.0, 0.0));  // 0: never
  s.record(reached, 71.0);
  EXPECT_EQ(s.count(), 0);
  EXPECT_FALSE(s.exhausted(200.0, 60.0));
  // Few failures over a long time are not one either: goals driven to for
  // a while and then found unreachable, mapping on the way.
  for (int i = 0; i < n - 1; ++i) s.record(fail, 300.0 + 2.0 * i);
  EXPECT_FALSE(s.exhausted(1000.0, 60.0));
  s.record(fail, 1000.0);
  EXPECT_TRUE(s.exhausted(1000.0, 60.0));
}

TEST(Blacklist, NearMeansStrictlyWithinTheRadius) {
  Blacklist b;
  EXPECT_FALSE(b.near({0.0, 0.0}, 1.0));
  b.add({0.0, 0.0});
  EXPECT_TRUE(b.near({0.5, 0.0}, 1.0));
  EXPECT_FALSE(b.near({1.0, 0.0}, 1.0));
}

// A planner that went A, B, A and would go to B again is oscillating;
// any other sequence is not.
TEST(SwitchHistory, TellsARepeatedSwitchBackFromAnyOther) {
  const Vec2 a{1.0, 2.0}, b{5.0, 2.0}, c{3.0, 7.0};
  SwitchHistory h;
  h.record(a);
  h.record(b);
  EXPECT_FALSE(h.repeats(b, a));  // B, then back to A once: a change of mind, allowed
  h.record(a);
  EXPECT_TRUE(h.repeats(a, b));   // A, B, A, then B again
  EXPECT_FALSE(h.repeats(a, c));  // a third place is no oscillation
  EXPECT_FALSE(h.repeats(b, b));  // holding something else than the last target
  h.record(c);                    // B, A, C: the pattern is gone
  EXPECT_FALSE(h.repeats(c, a));
  h.record(a);
  h.record(c);                    // C, A, C
  EXPECT_TRUE(h.repeats(c, a));
}

}  // namespace
}  // namespace hphs
