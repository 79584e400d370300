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

TEST(Blacklist, NearMeansStrictlyWithinTheRadius) {
  Blacklist b;
  EXPECT_FALSE(b.near({0.0, 0.0}, 1.0));
  b.add({0.0, 0.0});
  EXPECT_TRUE(b.near({0.5, 0.0}, 1.0));
  EXPECT_FALSE(b.near({1.0, 0.0}, 1.0));
}

}  // namespace
}  // namespace hphs
