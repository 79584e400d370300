// What navigation reports back to the planner about the goal it was given.
#pragma once

#include <cstdint>

#include "sim/core/geometry.h"

namespace hphs {

// What navigation reports about a goal it was given.
struct NavEvent {
  enum class Kind { kReached, kUnreachable };
  Kind kind = Kind::kReached;
  Vec2 goal;
  // The id the goal was handed over with (Navigation::set_goal), so that a
  // planner matches its reports by id (planner/common/goal_tracker.h).
  uint64_t goal_id = 0;
};

}  // namespace hphs
