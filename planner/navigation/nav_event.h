// What navigation reports back to the planner about the goal it was given.
#pragma once

#include "sim/core/geometry.h"

namespace hphs {

// What navigation reports about a goal it was given.
struct NavEvent {
  enum class Kind { kReached, kUnreachable };
  Kind kind = Kind::kReached;
  Vec2 goal;
};

}  // namespace hphs
